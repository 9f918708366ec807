#include "pcflow/runtime/node_key.hpp"

#include <nlohmann/json.hpp>

#include "pcflow/graph/path_identity.hpp"

namespace pcflow {

std::string canonicalParams(const PipelineNode& node, FileDigests& files) {
  nlohmann::json params = nlohmann::json::object();  // keys sorted: canonical
  for (const auto& param : node.spec().params()) {
    auto value = node.params.find(param.name());
    if (value == node.params.end()) continue;
    if (param.kind() == ParamKind::inputPath) {
      const std::string& path = std::get<std::string>(value->second);
      auto content = [&](const std::string& file) {
        const auto digest = files.of(file);
        return digest ? digest->hex() : "missing";
      };
      params[param.name()] = {{"content", content(path)}};
      // only when there are any, so the keys of single-file reads stay as they were
      for (const std::string& other : param.filesAlsoRead(path))
        params[param.name()]["also"].push_back(content(other));
    } else if (param.kind() == ParamKind::outputPath) {
      // the file this run writes: the same relative path run from another
      // folder is another file, and a hit there would write nothing
      params[param.name()] = {{"writes", absoluteNormalPath(std::get<std::string>(value->second)).string()}};
    } else {
      params[param.name()] = param.toJson(value->second);
    }
  }
  return params.dump();
}

Digest nodeKey(const PipelineNode& node, const InputDigests& inputs, FileDigests& files) {
  Hasher hasher;
  hasher.text("pcflow node key 1")
      .text(node.spec().type())
      .u64(static_cast<std::uint64_t>(node.spec().implementationVersion()))
      .text(canonicalParams(node, files));
  for (const auto& [port, digests] : inputs) {
    hasher.text(port).u64(digests.size());
    for (const auto& digest : digests) hasher.digest(digest);
  }
  return hasher.finish();
}

}  // namespace pcflow
