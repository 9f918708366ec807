// The YAML loader and validator (DESIGN.md, "Pipelines"): every rule is
// checked before anything runs, and every error found is reported at once.
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <tuple>

#include "pcflow/graph/mesh.hpp"
#include "pcflow/graph/path_identity.hpp"
#include "pcflow/graph/pipeline.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow {
namespace {

constexpr int kFormatVersion = 1;

class Loader {
 public:
  Loader(const Registry& registry, const LoadOptions& options, std::string file)
      : registry_(registry), options_(options), file_(std::move(file)) {}

  Pipeline load(const std::string& text);

 private:
  // ---- errors
  SourceLocation at(const YAML::Mark& mark) const {
    return {file_, mark.is_null() ? 0 : mark.line + 1, mark.is_null() ? 0 : mark.column + 1};
  }
  SourceLocation at(const YAML::Node& node) const { return at(node.Mark()); }
  void error(SourceLocation where, std::string message, std::string hint = {}) {
    diagnostics_.push_back({std::move(where), std::move(message), std::move(hint)});
  }

  void checkDuplicateKeys(const std::string& text);
  void collectComments(const std::string& text, Pipeline& pipeline);
  bool checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what);
  void loadParams(const YAML::Node& section, Pipeline& pipeline);
  void applyOverrides(Pipeline& pipeline, std::map<std::string, std::vector<std::pair<std::string, std::string>>>& nodeOverrides);
  void loadNode(const std::string& id, const YAML::Node& idNode, const YAML::Node& body, const Pipeline& pipeline,
                const std::vector<std::pair<std::string, std::string>>& overrides, PipelineNode& node);
  std::optional<YAML::Node> substitute(const YAML::Node& value, const Pipeline& pipeline);
  std::optional<ParamText> toParamText(const YAML::Node& value, const SourceLocation& where, const std::string& what);
  void parseParam(const Param& param, const YAML::Node& written, SourceLocation where, const Pipeline& pipeline,
                  PipelineNode& node);
  void checkPath(const Param& param, const std::string& path, const SourceLocation& where, const std::string& what);
  void noteFileUse(const PipelineNode& node, const Param& param, const SourceLocation& where);
  void checkFileUses(const Pipeline& pipeline);
  void loadWires(const YAML::Node& in, PipelineNode& node);
  void resolveWires(Pipeline& pipeline);
  void order(Pipeline& pipeline);
  void checkColumns(Pipeline& pipeline);

  const Registry& registry_;
  const LoadOptions& options_;
  std::string file_;
  std::vector<Diagnostic> diagnostics_;

  // The files path parameters read and write, by (node, parameter): an
  // override replaces what the file wrote.
  struct FileUse {
    std::string node;
    ParamKind kind;
    std::string path;            // as given
    std::filesystem::path file;  // the directory entry (absoluteNormalPath): what is compared
    std::filesystem::path opens;  // for a read, the file it opens (links followed)
    SourceLocation where;
  };
  std::map<std::pair<std::string, std::string>, FileUse> fileUses_;
};

// ---- duplicate keys: yaml-cpp 0.7 keeps the last of two equal keys silently,
// so the event stream is checked first.
class DuplicateKeyFinder : public YAML::EventHandler {
 public:
  explicit DuplicateKeyFinder(std::function<void(const YAML::Mark&, const std::string&)> report)
      : report_(std::move(report)) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { node(nullptr, {}); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { node(nullptr, {}); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(&value, mark);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(nullptr, {});
    frames_.push_back({false, true, {}});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(nullptr, {});
    frames_.push_back({true, true, {}});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool isMap;
    bool expectingKey;
    std::set<std::string> keys;
  };
  void node(const std::string* scalar, const YAML::Mark& mark) {
    if (frames_.empty() || !frames_.back().isMap) return;
    Frame& frame = frames_.back();
    if (frame.expectingKey && scalar && !frame.keys.insert(*scalar).second) report_(mark, *scalar);
    frame.expectingKey = !frame.expectingKey;
  }
  std::function<void(const YAML::Mark&, const std::string&)> report_;
  std::vector<Frame> frames_;
};

void Loader::checkDuplicateKeys(const std::string& text) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DuplicateKeyFinder finder([&](const YAML::Mark& mark, const std::string& key) {
    error(at(mark), "duplicate key '" + key + "'", "each key may appear once in a mapping");
  });
  parser.HandleNextDocument(finder);
}

void Loader::collectComments(const std::string& text, Pipeline& pipeline) {
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] == '#') pipeline.comments.emplace_back(number, line.substr(first));
  }
}

bool Loader::checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) {
  bool ok = true;
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      error(at(entry.first), "unknown key '" + key + "' in " + what, didYouMean(key, allowed, "valid keys"));
      ok = false;
    }
  }
  return ok;
}

// A hint for a YAML syntax error: the one mistake YAML makes easy here is a
// ${reference} inside { } or [ ], where braces are syntax.
std::string yamlHint(const std::string& text, const YAML::Mark& mark) {
  std::istringstream lines(text);
  std::string line;
  for (int number = 0; std::getline(lines, line); ++number) {
    if (number < mark.line - 1) continue;
    if (line.find("${") != std::string::npos)
      return "inside { } or [ ], quote parameter references: \"${name}\"";
    if (number > mark.line) break;
  }
  return "check the indentation and the brackets near here";
}

std::string emit(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

// [A-Za-z_][A-Za-z0-9_-]*, at most kMaxIdentifier characters, scanned by
// hand: std::regex recurses once a character and overflowed the stack on a
// 40,000-character node id.
constexpr std::size_t kMaxIdentifier = 256;
bool isIdentifier(const std::string& name) {
  if (name.size() > kMaxIdentifier) return false;
  auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (name.empty() || !letter(name[0])) return false;
  return std::all_of(name.begin() + 1, name.end(), [&](char c) { return letter(c) || digit(c) || c == '-'; });
}

void Loader::loadParams(const YAML::Node& section, Pipeline& pipeline) {
  if (!section.IsMap()) {
    error(at(section), "'params' must be a mapping of parameter names to { default: ..., doc: ... }");
    return;
  }
  for (const auto& entry : section) {
    PipelineParam param;
    param.name = entry.first.Scalar();
    param.where = at(entry.first);
    if (!isIdentifier(param.name)) {
      error(param.where, "parameter name '" + echoable(param.name) + "' is not an identifier",
            "use letters, digits, '_' and '-', at most " + std::to_string(kMaxIdentifier) + " characters");
      continue;
    }
    const YAML::Node& body = entry.second;
    if (!body.IsMap()) {
      error(at(body), "pipeline parameter '" + param.name + "' must be a mapping",
            "write `" + param.name + ": { default: " + (body.IsScalar() ? body.Scalar() : "...") + " }`");
      continue;
    }
    checkKeys(body, {"default", "doc"}, "pipeline parameter '" + param.name + "'");
    if (body["default"]) {
      param.defaultText = emit(body["default"]);
      param.value = *param.defaultText;
    }
    if (body["doc"]) param.doc = body["doc"].as<std::string>("");
    pipeline.params.push_back(std::move(param));
  }
}

void Loader::applyOverrides(Pipeline& pipeline,
                            std::map<std::string, std::vector<std::pair<std::string, std::string>>>& nodeOverrides) {
  for (const std::string& override : options_.overrides) {
    const SourceLocation where{"--set " + override, 0, 0};
    const auto equals = override.find('=');
    if (equals == std::string::npos || equals == 0) {
      error(where, "an override must be NAME=VALUE or NODE.PARAM=VALUE");
      continue;
    }
    const std::string name = override.substr(0, equals);
    const std::string value = override.substr(equals + 1);
    try {
      YAML::Load(value);
    } catch (const YAML::Exception& e) {
      error(where, "the value is not valid YAML: " + e.msg);
      continue;
    }
    const auto dot = name.find('.');
    if (dot == std::string::npos) {
      auto found = std::find_if(pipeline.params.begin(), pipeline.params.end(),
                                [&](const PipelineParam& p) { return p.name == name; });
      if (found == pipeline.params.end()) {
        std::vector<std::string> names;
        for (const auto& p : pipeline.params) names.push_back(p.name);
        error(where, "unknown pipeline parameter '" + name + "'",
              didYouMean(name, names, "pipeline parameters") + "; use NODE.PARAM to set a node's parameter");
        continue;
      }
      found->value = value;
    } else {
      nodeOverrides[name.substr(0, dot)].emplace_back(name.substr(dot + 1), value);
    }
  }
  for (const auto& param : pipeline.params)
    if (param.value.empty() && !param.defaultText)
      error(param.where, "pipeline parameter '" + param.name + "' has no default and is not set",
            "pass --set " + param.name + "=VALUE");
}

// ${name} substitution: a whole-value reference keeps the parameter's YAML
// type (a number, a list); inside text it is spliced in as text.
std::optional<YAML::Node> Loader::substitute(const YAML::Node& value, const Pipeline& pipeline) {
  if (value.IsSequence()) {
    YAML::Node result(YAML::NodeType::Sequence);
    for (const auto& item : value) {
      auto substituted = substitute(item, pipeline);
      if (!substituted) return std::nullopt;
      result.push_back(*substituted);
    }
    return result;
  }
  if (!value.IsScalar()) return value;
  const std::string& text = value.Scalar();
  auto lookup = [&](const std::string& name) -> const PipelineParam* {
    for (const auto& param : pipeline.params) {
      // A parameter without default that is not set was reported by
      // applyOverrides; its empty value must not raise a second, misleading
      // error here ("has no value", "is a list").
      if (param.name == name) return param.value.empty() && !param.defaultText ? nullptr : &param;
    }
    std::vector<std::string> names;
    for (const auto& param : pipeline.params) names.push_back(param.name);
    error(at(value), "unknown pipeline parameter '${" + echoable(name) + "}'",
          didYouMean(name, names, "declared parameters"));
    return nullptr;
  };
  // the references ${name}, scanned by hand (std::regex overflowed the stack
  // on a 30,000-character one)
  struct Reference {
    std::size_t begin = 0, end = 0;  // [begin, end) spans "${...}"
    std::string name;
  };
  std::vector<Reference> references;
  for (std::size_t from = text.find("${"); from != std::string::npos; from = text.find("${", from)) {
    const std::size_t close = text.find('}', from + 2);
    if (close == std::string::npos) {
      error(at(value), "'${' without a closing '}' in '" + echoable(text) + "'", "a parameter reference is ${name}");
      return std::nullopt;
    }
    references.push_back({from, close + 1, text.substr(from + 2, close - from - 2)});
    from = close + 1;
  }
  if (references.empty()) return value;
  if (references.size() == 1 && references[0].begin == 0 && references[0].end == text.size()) {
    const PipelineParam* param = lookup(references[0].name);
    if (!param) return std::nullopt;
    return YAML::Load(param->value);
  }
  std::string result;
  std::size_t begin = 0;
  bool ok = true;
  for (const Reference& reference : references) {
    result.append(text, begin, reference.begin - begin);
    begin = reference.end;
    const PipelineParam* param = lookup(reference.name);
    if (!param) {
      ok = false;
      continue;
    }
    const YAML::Node node = YAML::Load(param->value);
    if (!node.IsScalar()) {
      error(at(value), "'${" + param->name + "}' is a list and cannot be spliced into text");
      ok = false;
      continue;
    }
    result += node.Scalar();
  }
  if (!ok) return std::nullopt;
  result.append(text, begin, std::string::npos);
  return YAML::Node(result);
}

std::optional<ParamText> Loader::toParamText(const YAML::Node& value, const SourceLocation& where,
                                             const std::string& what) {
  ParamText text;
  if (value.IsScalar()) {
    text.scalar = value.Scalar();
    return text;
  }
  if (value.IsSequence()) {
    text.isList = true;
    for (const auto& item : value) {
      if (!item.IsScalar()) {
        error(where, what + ": list items must be plain values");
        return std::nullopt;
      }
      text.items.push_back(item.Scalar());
    }
    return text;
  }
  error(where, what + (value.IsNull() ? " has no value" : " must be a value or a list, not a mapping"));
  return std::nullopt;
}

void Loader::parseParam(const Param& param, const YAML::Node& written, SourceLocation where, const Pipeline& pipeline,
                        PipelineNode& node) {
  const std::string what = "parameter '" + param.name() + "' of node '" + node.id + "'";
  auto value = substitute(written, pipeline);
  if (!value) return;
  auto text = toParamText(*value, where, what);
  if (!text) return;
  try {
    node.params[param.name()] = param.parse(*text);
  } catch (const ParamError& e) {
    error(std::move(where), what + ": " + e.what(), e.hint());
    return;
  }
  if (param.kind() == ParamKind::inputPath || param.kind() == ParamKind::outputPath) {
    checkPath(param, std::get<std::string>(node.params[param.name()]), where, what);
    noteFileUse(node, param, where);
  }
}

void Loader::noteFileUse(const PipelineNode& node, const Param& param, const SourceLocation& where) {
  const std::string& path = std::get<std::string>(node.params.at(param.name()));
  // an output through a symbolic link writes its target (AtomicFile), so
  // outputs compare by the file they reach
  const bool writes = param.kind() == ParamKind::outputPath;
  fileUses_[{node.id, param.name()}] = {node.id, param.kind(), path,
                                        writes ? resolvedPath(path) : absoluteNormalPath(path), resolvedPath(path),
                                        where};
}

// Two nodes writing one file leave one of the outputs, and both would count
// as cache hits. A node reading a file another node writes reads it before
// or after the write, as the scheduler happens to order them, unless wires
// lead from the writer to the reader.
void Loader::checkFileUses(const Pipeline& pipeline) {
  std::vector<const FileUse*> uses;
  for (const auto& [key, use] : fileUses_) uses.push_back(&use);
  std::stable_sort(uses.begin(), uses.end(), [](const FileUse* a, const FileUse* b) {
    return std::tie(a->where.line, a->where.column) < std::tie(b->where.line, b->where.column);
  });
  auto dependsOn = [&](const std::string& reader, const std::string& writer) {
    std::set<std::string> seen;
    std::vector<std::string> pending{reader};
    while (!pending.empty()) {
      const PipelineNode* node = pipeline.find(pending.back());
      pending.pop_back();
      if (!node) continue;
      for (const auto& [port, wires] : node->inputs)
        for (const auto& wire : wires) {
          if (wire.node == writer) return true;
          if (seen.insert(wire.node).second) pending.push_back(wire.node);
        }
    }
    return false;
  };
  std::map<std::filesystem::path, const FileUse*> firstWriter;
  for (const FileUse* use : uses) {
    if (use->kind != ParamKind::outputPath) continue;
    const auto [writer, first] = firstWriter.emplace(use->file, use);
    if (!first)
      error(use->where,
            "node '" + use->node + "' writes '" + use->path + "', which node '" + writer->second->node +
                "' also writes (" + writer->second->where.text() + ")",
            "give each its own file: one would overwrite the other's output");
  }
  for (const FileUse* use : uses) {
    if (use->kind != ParamKind::inputPath) continue;
    auto writer = firstWriter.find(use->file);
    if (writer == firstWriter.end()) writer = firstWriter.find(use->opens);  // a link to a written file
    if (writer == firstWriter.end() || writer->second->node == use->node || dependsOn(use->node, writer->second->node))
      continue;
    const std::string& writerId = writer->second->node;
    if (dependsOn(writerId, use->node)) {
      error(writer->second->where,
            "node '" + writerId + "' writes '" + writer->second->path + "', the file node '" + use->node +
                "' reads (" + use->where.text() + "): the output would replace its own input",
            "write the result to another file");
      continue;
    }
    error(use->where,
          "node '" + use->node + "' reads '" + use->path + "', which node '" + writerId + "' writes (" +
              writer->second->where.text() + "), but no wires lead from '" + writerId + "' to it",
          "wire the value '" + writerId + "' writes instead: its file may be read before or after it is written");
  }
}

// Files are checked before anything runs: an input must be readable, an
// output's folder (or its nearest existing parent, created at write time)
// writable — not discovered after an hour of work.
void Loader::checkPath(const Param& param, const std::string& path, const SourceLocation& where,
                       const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code code;
  if (param.kind() == ParamKind::inputPath) {
    if (!fs::exists(path, code))
      error(where, what + ": input file '" + path + "' does not exist",
            "relative paths start from the working directory, " + fs::current_path(code).string());
    else if (fs::is_directory(path, code))
      error(where, what + ": '" + path + "' is a folder, not a file");
    else if (!fs::is_regular_file(path, code))  // opening a FIFO would wait for a writer forever
      error(where, what + ": '" + path + "' is not a regular file (a FIFO, a device or a socket)",
            "pcflow reads an input whole and hashes it for the cache: copy the data to a file");
    else if (::access(path.c_str(), R_OK) != 0)
      error(where, what + ": input file '" + path + "' is not readable");
    return;
  }
  // "out/new/" names a folder too, even before it exists: the write would
  // fail only once everything before it had run
  const fs::path name = fs::path(path).filename();
  if (fs::is_directory(path, code) || name.empty() || name == "." || name == "..") {
    error(where, what + ": output '" + path + "' is a folder", "name a file inside it");
    return;
  }
  fs::path folder = fs::absolute(path, code).parent_path();
  while (!folder.empty() && !fs::exists(folder, code) && folder != folder.parent_path()) folder = folder.parent_path();
  if (!fs::is_directory(folder, code) || ::access(folder.c_str(), W_OK) != 0)
    error(where, what + ": cannot write '" + path + "': '" + folder.string() + "' is not a writable folder");
}

void Loader::loadWires(const YAML::Node& in, PipelineNode& node) {
  if (!in.IsMap()) {
    error(at(in), "'in' of node '" + node.id + "' must map input ports to nodes", "e.g. in: { points: raw }");
    return;
  }
  const NodeSpec& spec = node.spec();
  for (const auto& entry : in) {
    const std::string port = entry.first.Scalar();
    const PortSpec* input = spec.findInput(port);
    if (!input) {
      error(at(entry.first), "node type " + spec.type() + " has no input '" + port + "'",
            didYouMean(port, spec.inputNames(), "inputs"));
      continue;
    }
    std::vector<YAML::Node> items;
    if (entry.second.IsSequence()) {
      for (const auto& item : entry.second) items.push_back(item);
      if (!input->options.multiple && items.size() != 1) {
        error(at(entry.second), "input '" + port + "' of node '" + node.id + "' takes one wire, not a list");
        node.inputs.try_emplace(port);  // written, though wrongly: no second "needs input" error
        continue;
      }
    } else {
      items.push_back(entry.second);
    }
    for (const auto& item : items) {
      if (!item.IsScalar() || item.Scalar().empty()) {
        error(at(item), "a wire is written `node` or `node.port`");
        node.inputs.try_emplace(port);  // written, though wrongly: no second "needs input" error
        continue;
      }
      Wire wire;
      wire.written = item.Scalar();
      wire.where = at(item);
      const auto dot = wire.written.find('.');
      wire.node = wire.written.substr(0, dot);
      if (dot != std::string::npos) wire.port = wire.written.substr(dot + 1);
      node.inputs[port].push_back(wire);
    }
  }
}

void Loader::loadNode(const std::string& id, const YAML::Node& idNode, const YAML::Node& body,
                      const Pipeline& pipeline, const std::vector<std::pair<std::string, std::string>>& overrides,
                      PipelineNode& node) {
  node.id = id;
  node.where = at(idNode);
  if (!body.IsMap()) {
    error(at(body), "node '" + id + "' must be a mapping with a 'type'", "e.g. " + id + ": { type: KNN, ... }");
    return;
  }
  checkKeys(body, {"type", "in", "params", "doc"}, "node '" + id + "'");
  if (!body["type"] || !body["type"].IsScalar()) {
    error(node.where, "node '" + id + "' has no 'type'", "add e.g. `type: ReadPoints`");
    return;
  }
  const std::string type = body["type"].Scalar();
  node.type = registry_.find(type);
  if (!node.type) {
    error(at(body["type"]), "unknown node type '" + type + "'",
          didYouMean(type, registry_.typeNames(), "node types (see `pcflow nodes`)"));
    return;
  }
  if (body["doc"]) node.doc = body["doc"].as<std::string>("");
  const NodeSpec& spec = node.spec();

  // parameters: written ones, then --set overrides, then defaults
  std::set<std::string> given;
  if (const YAML::Node params = body["params"]) {
    if (!params.IsMap()) {
      error(at(params), "'params' of node '" + id + "' must be a mapping");
    } else {
      for (const auto& entry : params) {
        const std::string name = entry.first.Scalar();
        node.writtenParams.emplace_back(name, emit(entry.second));
        const Param* param = spec.findParam(name);
        if (!param) {
          error(at(entry.first), "node type " + spec.type() + " has no parameter '" + name + "'",
                didYouMean(name, spec.paramNames(), "parameters (see `pcflow describe " + spec.type() + "`)"));
          continue;
        }
        given.insert(name);
        parseParam(*param, entry.second, at(entry.second), pipeline, node);
      }
    }
  }
  for (const auto& [name, value] : overrides) {
    const SourceLocation where{"--set " + id + "." + name + "=" + value, 0, 0};
    const Param* param = spec.findParam(name);
    if (!param) {
      error(where, "node type " + spec.type() + " has no parameter '" + name + "'",
            didYouMean(name, spec.paramNames(), "parameters"));
      continue;
    }
    given.insert(name);
    parseParam(*param, YAML::Load(value), where, pipeline, node);
  }
  for (const auto& param : spec.params()) {
    if (given.count(param.name())) continue;
    if (param.defaultValue()) {
      node.params[param.name()] = *param.defaultValue();
      if (param.kind() == ParamKind::inputPath || param.kind() == ParamKind::outputPath)
        noteFileUse(node, param, node.where);
    } else if (param.required())
      error(node.where, "node '" + id + "' (" + spec.type() + ") needs parameter '" + param.name() + "'",
            param.name() + " is " + param.typeDescription());
  }

  const YAML::Node in = body["in"];
  if (in) loadWires(in, node);
  // an `in:` that is not a mapping was reported: its inputs are not also "missing"
  const bool inputsReadable = !in || in.IsMap();
  for (const auto& input : spec.inputs())
    if (inputsReadable && !input.options.optional && !node.inputs.count(input.name))
      error(node.where, "node '" + id + "' (" + spec.type() + ") needs input '" + input.name + "' (" +
                            input.typeName() + ")",
            "wire it: in: { " + input.name + ": NODE }");
  const auto& anyOf = spec.anyInputRequired();
  if (inputsReadable && !anyOf.empty() &&
      std::none_of(anyOf.begin(), anyOf.end(), [&](const std::string& name) { return node.inputs.count(name) > 0; })) {
    std::string names;
    for (const auto& name : anyOf) names += (names.empty() ? "'" : " or '") + name + "'";
    error(node.where, "node '" + id + "' (" + spec.type() + ") needs input " + names,
          "wire at least one: in: { " + anyOf.front() + ": NODE }");
  }
}

void Loader::resolveWires(Pipeline& pipeline) {
  std::vector<std::string> ids;
  for (const auto& node : pipeline.nodes) ids.push_back(node.id);
  for (auto& node : pipeline.nodes) {
    if (!node.type) continue;
    for (auto& [port, wires] : node.inputs) {
      const PortSpec* input = node.spec().findInput(port);
      for (auto& wire : wires) {
        const PipelineNode* producer = pipeline.find(wire.node);
        if (!producer) {
          error(wire.where, "node '" + node.id + "' reads from unknown node '" + wire.node + "'",
                didYouMean(wire.node, ids, "nodes"));
          continue;
        }
        if (!producer->type) continue;  // already reported
        const NodeSpec& from = producer->spec();
        if (from.outputs().empty()) {
          error(wire.where, "node '" + wire.node + "' (" + from.type() + ") has no outputs to read");
          continue;
        }
        if (wire.port.empty()) {
          if (from.outputs().size() > 1) {
            error(wire.where, "node '" + wire.node + "' has several outputs; say which",
                  "write " + wire.node + "." + from.outputs().front().name + " (outputs: " +
                      [&] { std::string list; for (const auto& o : from.outputs()) list += (list.empty() ? "" : ", ") + o.name; return list; }() +
                      ")");
            continue;
          }
          wire.port = from.outputs().front().name;
        }
        const PortSpec* output = from.findOutput(wire.port);
        if (!output) {
          error(wire.where, "node '" + wire.node + "' (" + from.type() + ") has no output '" + wire.port + "'",
                didYouMean(wire.port, from.outputNames(), "outputs"));
          continue;
        }
        if (output->type->name() != input->type->name())
          error(wire.where,
                "type mismatch: input '" + port + "' of node '" + node.id + "' takes a " + input->typeName() +
                    ", but '" + wire.node + "." + wire.port + "' is a " + output->typeName());
      }
    }
  }
}

// Topological order (Kahn), file order among ready nodes; reports cycles.
void Loader::order(Pipeline& pipeline) {
  const std::size_t count = pipeline.nodes.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < count; ++i) index[pipeline.nodes[i].id] = i;
  std::vector<std::vector<std::size_t>> producers(count);
  for (std::size_t i = 0; i < count; ++i)
    for (const auto& [port, wires] : pipeline.nodes[i].inputs)
      for (const auto& wire : wires)
        if (auto found = index.find(wire.node); found != index.end()) producers[i].push_back(found->second);

  std::vector<bool> placed(count, false);
  std::vector<std::size_t> sorted;
  for (bool progress = true; progress && sorted.size() < count;) {
    progress = false;
    for (std::size_t i = 0; i < count; ++i) {
      if (placed[i]) continue;
      if (std::all_of(producers[i].begin(), producers[i].end(), [&](std::size_t p) { return placed[p]; })) {
        placed[i] = true;
        sorted.push_back(i);
        progress = true;
        break;  // restart from the top: file order among ready nodes
      }
    }
  }
  if (sorted.size() < count) {
    // walk back through unplaced producers until a node repeats: that is a cycle
    std::size_t start = 0;
    while (placed[start]) ++start;
    std::vector<std::size_t> path{start};
    std::vector<int> seenAt(count, -1);
    seenAt[start] = 0;
    for (;;) {
      std::size_t next = 0;
      for (std::size_t p : producers[path.back()])
        if (!placed[p]) { next = p; break; }
      if (seenAt[next] >= 0) {
        std::string cycle;
        for (std::size_t k = static_cast<std::size_t>(seenAt[next]); k < path.size(); ++k)
          cycle = pipeline.nodes[path[k]].id + (cycle.empty() ? "" : " -> ") + cycle;
        // `cycle` now runs in data-flow order from path.back() to `next`, and
        // `next` feeds path.back(): start it at `next` so it closes on itself
        // ("a -> b -> a"; appending `next` gave "b -> a -> a").
        cycle = pipeline.nodes[next].id + " -> " + cycle;
        error(pipeline.nodes[next].where, "the pipeline has a cycle: " + cycle,
              "a node cannot depend on its own output");
        break;
      }
      seenAt[next] = static_cast<int>(path.size());
      path.push_back(next);
    }
    return;
  }
  std::vector<PipelineNode> ordered;
  for (std::size_t i : sorted) ordered.push_back(std::move(pipeline.nodes[i]));
  pipeline.nodes = std::move(ordered);
}

void Loader::checkColumns(Pipeline& pipeline) {
  for (auto& node : pipeline.nodes) {
    const NodeSpec& spec = node.spec();
    auto columnsOf = [&](const Wire& wire) -> std::optional<std::vector<std::string>> {
      const PipelineNode* producer = pipeline.find(wire.node);
      auto found = producer->outputColumns.find(wire.port);
      return found == producer->outputColumns.end() ? std::nullopt : found->second;
    };
    auto unorientedOf = [&](const Wire& wire) -> std::vector<std::string> {
      const PipelineNode* producer = pipeline.find(wire.node);
      auto found = producer->unorientedColumns.find(wire.port);
      return found == producer->unorientedColumns.end() ? std::vector<std::string>{} : found->second;
    };
    for (const auto& input : spec.inputs()) {
      if (node.inputs.count(input.name))
        for (const auto& wire : node.inputs.at(input.name))
          for (const auto& column : unorientedOf(wire))
            if (std::find(input.options.needsOriented.begin(), input.options.needsOriented.end(), column) !=
                input.options.needsOriented.end())
              error(wire.where,
                    "input '" + input.name + "' of node '" + node.id + "' (" + spec.type() + ") needs an oriented '" +
                        column + "', but the '" + column + "' of '" + wire.node + "." + wire.port +
                        "' has no consistent sign",
                    "orient it first: an OrientNormals node between them");
    }
    for (const auto& input : spec.inputs()) {
      std::vector<std::string> needs = input.options.needs;
      if (input.options.needsFor)
        for (auto& name : input.options.needsFor(node.params)) needs.push_back(std::move(name));
      if (needs.empty() || !node.inputs.count(input.name)) continue;
      const bool mesh = input.type->name() == typeOf<Mesh>().name();
      for (const auto& wire : node.inputs.at(input.name)) {
        const auto columns = columnsOf(wire);
        if (!columns) continue;  // unknown until run: checked by the node
        for (const auto& needed : needs)
          if (std::find(columns->begin(), columns->end(), needed) == columns->end()) {
            std::string present;
            for (const auto& c : *columns) present += (present.empty() ? "" : ", ") + c;
            error(wire.where,
                  "input '" + input.name + "' of node '" + node.id + "' (" + spec.type() + ") needs " +
                      (mesh ? "vertex column '" : "column '") + needed + "', but '" + wire.node + "." + wire.port +
                      "' carries " + (present.empty() ? "no columns" : "only [" + present + "]"),
                  needed == "normal" && !mesh ? "estimate normals first, e.g. with a PCAFrame node"
                                              : "compute '" + needed + "' upstream");
          }
      }
    }
    for (const auto& output : spec.outputs()) {
      if (!output.carriesColumns()) continue;
      std::optional<std::vector<std::string>> columns = std::vector<std::string>{};
      std::vector<std::string> unoriented;
      if (const PortSpec* passed = spec.passedInput(output)) {
        auto wires = node.inputs.find(passed->name);
        if (wires != node.inputs.end() && !wires->second.empty()) {
          columns = columnsOf(wires->second.front());
          unoriented = unorientedOf(wires->second.front());
        }
      }
      // what this output adds is oriented unless it says otherwise
      const std::vector<std::string> passedUnoriented = unoriented;
      std::erase_if(unoriented, [&](const std::string& c) {
        return std::find(output.options.adds.begin(), output.options.adds.end(), c) != output.options.adds.end();
      });
      for (const auto& column : output.options.unoriented) {
        const bool inputHasIt = columns && std::find(columns->begin(), columns->end(), column) != columns->end();
        const bool inputSigned = inputHasIt && std::find(passedUnoriented.begin(), passedUnoriented.end(), column) ==
                                                   passedUnoriented.end();
        if (!(output.options.signsFromInput && inputSigned)) unoriented.push_back(column);
      }
      node.unorientedColumns[output.name] = std::move(unoriented);
      if (const ColumnProbe* probe = spec.columnProbe(output.name)) {
        try {
          columns = (*probe)(node.params, columns);
        } catch (const std::exception& e) {
          error(node.where, "node '" + node.id + "' (" + spec.type() + "): " + e.what());
          columns.reset();
        }
      }
      if (columns) {
        for (const auto& added : output.options.adds)
          if (std::find(columns->begin(), columns->end(), added) == columns->end()) columns->push_back(added);
        std::sort(columns->begin(), columns->end());
      }
      node.outputColumns[output.name] = std::move(columns);
    }
  }
}

Pipeline Loader::load(const std::string& text) {
  Pipeline pipeline;
  YAML::Node root;
  try {
    checkDuplicateKeys(text);
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      error({file_, 1, 1}, "the file holds " + std::to_string(documents.size()) + " YAML documents; a pipeline is one",
            "remove the '---' line and what follows, or put each pipeline in its own file");
      throw PipelineError(diagnostics_);
    }
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::Exception& e) {
    error(at(e.mark), "invalid YAML: " + e.msg, yamlHint(text, e.mark));
    throw PipelineError(diagnostics_);
  }
  collectComments(text, pipeline);
  if (!root.IsMap()) {
    error({file_, 1, 1}, root.IsNull() ? "the pipeline is empty" : "a pipeline must be a YAML mapping",
          "start with `pcflow: 1` and a `nodes:` section");
    throw PipelineError(diagnostics_);
  }
  checkKeys(root, {"pcflow", "name", "description", "params", "nodes"}, "the pipeline");
  if (!root["pcflow"]) {
    error({file_, 1, 1}, "missing the version key `pcflow: " + std::to_string(kFormatVersion) + "`",
          "add `pcflow: 1` as the first line");
  } else if (root["pcflow"].as<std::string>("") != std::to_string(kFormatVersion)) {
    error(at(root["pcflow"]),
          "unsupported pipeline format version '" + root["pcflow"].as<std::string>("?") + "'",
          "this pcflow reads `pcflow: " + std::to_string(kFormatVersion) + "`");
  }
  pipeline.name = root["name"] ? root["name"].as<std::string>("") : "";
  pipeline.nameWritten = !pipeline.name.empty();
  pipeline.description = root["description"] ? root["description"].as<std::string>("") : "";
  if (root["params"]) loadParams(root["params"], pipeline);
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> nodeOverrides;
  applyOverrides(pipeline, nodeOverrides);

  const YAML::Node nodes = root["nodes"];
  if (!nodes || !nodes.IsMap() || nodes.size() == 0) {
    error(nodes ? at(nodes) : SourceLocation{file_, 1, 1}, "the pipeline has no nodes",
          "add a `nodes:` mapping of node ids to { type: ..., in: ..., params: ... }");
  } else {
    for (const auto& entry : nodes) {
      const std::string id = entry.first.Scalar();
      if (!isIdentifier(id)) {
        error(at(entry.first), "node id '" + echoable(id) + "' is not an identifier",
              "use letters, digits, '_' and '-', at most " + std::to_string(kMaxIdentifier) +
                  " characters; '.' separates a node from its port in wires");
        continue;
      }
      pipeline.fileOrder.push_back(id);
      auto overrides = nodeOverrides.find(id);
      PipelineNode& node = pipeline.nodes.emplace_back();
      loadNode(id, entry.first, entry.second, pipeline,
               overrides == nodeOverrides.end() ? std::vector<std::pair<std::string, std::string>>{} : overrides->second,
               node);
      if (overrides != nodeOverrides.end()) nodeOverrides.erase(overrides);
    }
  }
  for (const auto& [id, overrides] : nodeOverrides)
    for (const auto& [name, value] : overrides)
      error({"--set " + id + "." + name + "=" + value, 0, 0}, "unknown node '" + id + "'",
            didYouMean(id, pipeline.fileOrder, "nodes"));

  resolveWires(pipeline);
  order(pipeline);
  checkFileUses(pipeline);
  // columns flow through resolved wires and typed parameters: only checked
  // once everything else is right
  if (!diagnostics_.empty()) throw PipelineError(diagnostics_);
  checkColumns(pipeline);
  if (!diagnostics_.empty()) throw PipelineError(diagnostics_);
  return pipeline;
}

}  // namespace

const PipelineNode* Pipeline::find(std::string_view id) const {
  for (const auto& node : nodes)
    if (node.id == id) return &node;
  return nullptr;
}

const PipelineNode& Pipeline::node(std::string_view id) const {
  if (const PipelineNode* found = find(id)) return *found;
  throw std::out_of_range("the pipeline has no node '" + std::string(id) + "'");
}

std::vector<std::string> Pipeline::consumersOf(std::string_view id) const {
  std::vector<std::string> consumers;
  for (const auto& node : nodes)
    for (const auto& [port, wires] : node.inputs)
      for (const auto& wire : wires)
        if (wire.node == id && std::find(consumers.begin(), consumers.end(), node.id) == consumers.end())
          consumers.push_back(node.id);
  return consumers;
}

std::vector<std::string> Pipeline::sinkIds() const {
  std::vector<std::string> sinks;
  for (const auto& node : nodes)
    if (consumersOf(node.id).empty()) sinks.push_back(node.id);
  return sinks;
}

Pipeline loadPipelineFile(const std::filesystem::path& file, const Registry& registry, const LoadOptions& options) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    Diagnostic unreadable;
    unreadable.where.file = file.string();
    unreadable.message = "cannot read the pipeline file";
    unreadable.hint = "check the path";
    throw PipelineError({unreadable});
  }
  std::ostringstream text;
  text << stream.rdbuf();
  Pipeline pipeline = Loader(registry, options, file.string()).load(text.str());
  pipeline.file = file;
  if (pipeline.name.empty()) pipeline.name = file.stem().string();
  return pipeline;
}

Pipeline loadPipelineText(const std::string& yaml, const Registry& registry, const LoadOptions& options) {
  Pipeline pipeline = Loader(registry, options, options.displayName).load(yaml);
  if (pipeline.name.empty()) pipeline.name = "pipeline";
  return pipeline;
}

}  // namespace pcflow
