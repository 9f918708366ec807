#include "pcflow/graph/schema_docs.hpp"

#include <map>
#include <sstream>

namespace pcflow {
namespace {

std::string defaultText(const Param& param) {
  if (param.defaultValue()) return param.toText(*param.defaultValue());
  return param.required() ? "(required)" : "(unset)";
}

// "`frame_status` grades `normal`, `surface_variation`", in `quote` marks.
std::string statusText(const StatusRole& role, const char* quote) {
  std::string text = quote + role.column + quote + " grades ";
  for (std::size_t i = 0; i < role.of.size(); ++i) text += (i ? ", " : "") + (quote + role.of[i] + quote);
  return text;
}

nlohmann::json portJson(const PortSpec& port) {
  nlohmann::json json{{"name", port.name}, {"type", port.typeName()}};
  if (!port.options.needs.empty()) json["needs_columns"] = port.options.needs;
  if (!port.options.adds.empty()) json["adds_columns"] = port.options.adds;
  for (const auto& role : port.options.status)
    json["status_columns"].push_back({{"column", role.column}, {"of", role.of}});
  if (port.options.optional) json["optional"] = true;
  if (port.options.multiple) json["multiple"] = true;
  if (!port.options.doc.empty()) json["doc"] = port.options.doc;
  return json;
}

std::string markdownCell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

const char* categoryTitle(const std::string& category) {
  static const std::map<std::string, const char*> titles = {
      {"sources", "Sources"},         {"attributes", "Attributes and perturbations"},
      {"neighborhoods", "Neighborhoods"}, {"frames", "Frames and normals"}, {"curvature", "Curvature"},
      {"smoothing", "Smoothing and denoising"}, {"holes", "Hole filling"},
      {"evaluation", "Evaluation"},   {"sinks", "Sinks"},                 {"other", "Other"}};
  auto found = titles.find(category);
  return found == titles.end() ? "Other" : found->second;
}

std::string versionText(const NodeSpec& spec) {
  return "Version " + std::to_string(spec.implementationVersion()) +
         (spec.deterministic() ? "." : "; nondeterministic, never cached.");
}

// A node's reference: title, summary and version, doc, ports, parameters.
// headingLevel 0: no title line, summary or version.
void nodeSectionMarkdown(const NodeSpec& spec, int headingLevel, std::ostream& out) {
  if (headingLevel > 0)
    out << "\n" << std::string(static_cast<std::size_t>(headingLevel), '#') << " " << spec.type() << "\n\n"
        << spec.summary() << ". " << versionText(spec) << "\n";
  if (!spec.docText().empty()) out << "\n" << spec.docText() << "\n";
  auto ports = [&](const char* title, const std::vector<PortSpec>& list) {
    if (list.empty()) return;
    out << "\n" << title << ":\n\n";
    for (const auto& port : list) {
      out << "- `" << port.name << "` (" << port.typeName() << (port.options.optional ? ", optional" : "")
          << (port.options.multiple ? ", list" : "") << ")";
      if (!port.options.needs.empty()) {
        out << " — needs";
        for (const auto& c : port.options.needs) out << " `" << c << "`";
      }
      if (!port.options.adds.empty()) {
        out << " — adds";
        for (const auto& c : port.options.adds) out << " `" << c << "`";
      }
      for (const auto& role : port.options.status) out << " (" << statusText(role, "`") << ")";
      if (!port.options.doc.empty()) out << ": " << port.options.doc;
      out << "\n";
    }
  };
  ports("Inputs", spec.inputs());
  ports("Outputs", spec.outputs());
  if (!spec.params().empty()) {
    out << "\n| parameter | type | default | description |\n|---|---|---|---|\n";
    for (const auto& param : spec.params()) {
      std::string doc = param.docText();
      if (param.autoAllowed()) doc += (doc.empty() ? "" : "; ") + std::string("auto: ") + param.autoMeaning();
      out << "| `" << param.name() << "` | " << markdownCell(param.typeDescription()) << " | `"
          << markdownCell(defaultText(param)) << "` | " << markdownCell(doc) << " |\n";
    }
  }
}

}  // namespace

nlohmann::json describeJson(const NodeSpec& spec) {
  nlohmann::json json;
  json["type"] = spec.type();
  json["summary"] = spec.summary();
  json["category"] = spec.categoryName();
  json["version"] = spec.implementationVersion();
  json["deterministic"] = spec.deterministic();
  if (!spec.docText().empty()) json["doc"] = spec.docText();
  json["inputs"] = nlohmann::json::array();
  for (const auto& port : spec.inputs()) json["inputs"].push_back(portJson(port));
  json["outputs"] = nlohmann::json::array();
  for (const auto& port : spec.outputs()) json["outputs"].push_back(portJson(port));
  json["params"] = nlohmann::json::array();
  for (const auto& param : spec.params()) {
    nlohmann::json entry{{"name", param.name()}, {"type", param.typeDescription()}, {"required", param.required()}};
    if (param.defaultValue()) entry["default"] = param.toJson(*param.defaultValue());
    if (!param.choices().empty()) entry["choices"] = param.choices();
    if (param.autoAllowed()) entry["auto"] = param.autoMeaning();
    if (!param.docText().empty()) entry["doc"] = param.docText();
    json["params"].push_back(std::move(entry));
  }
  return json;
}

std::string describeText(const NodeSpec& spec) {
  std::ostringstream out;
  out << spec.type() << " — " << spec.summary() << "\n";
  out << "  version " << spec.implementationVersion() << (spec.deterministic() ? "" : ", nondeterministic (never cached)")
      << "\n";
  if (!spec.docText().empty()) out << "\n  " << spec.docText() << "\n";
  auto ports = [&](const char* title, const std::vector<PortSpec>& list) {
    if (list.empty()) return;
    out << "\n" << title << ":\n";
    for (const auto& port : list) {
      out << "  " << port.name << " (" << port.typeName() << (port.options.optional ? ", optional" : "")
          << (port.options.multiple ? ", list" : "") << ")";
      if (!port.options.needs.empty()) {
        out << " needs [";
        for (std::size_t i = 0; i < port.options.needs.size(); ++i) out << (i ? ", " : "") << port.options.needs[i];
        out << "]";
      }
      if (!port.options.adds.empty()) {
        out << " adds [";
        for (std::size_t i = 0; i < port.options.adds.size(); ++i) out << (i ? ", " : "") << port.options.adds[i];
        out << "]";
      }
      for (const auto& role : port.options.status) out << " (" << statusText(role, "") << ")";
      if (!port.options.doc.empty()) out << ": " << port.options.doc;
      out << "\n";
    }
  };
  ports("inputs", spec.inputs());
  ports("outputs", spec.outputs());
  if (!spec.params().empty()) {
    out << "\nparameters:\n";
    for (const auto& param : spec.params()) {
      out << "  " << param.name() << " = " << defaultText(param) << "   " << param.typeDescription() << "\n";
      if (!param.docText().empty()) out << "      " << param.docText() << "\n";
      if (param.autoAllowed()) out << "      auto: " << param.autoMeaning() << "\n";
    }
  }
  return out.str();
}

std::string nodeReferenceMarkdown(const Registry& registry) {
  std::map<std::string, std::vector<const NodeSpec*>> byCategory;
  const std::vector<std::string> order = {"sources", "attributes", "neighborhoods", "frames",
                                          "curvature", "smoothing", "holes", "evaluation", "sinks", "other"};
  for (const auto& name : registry.typeNames()) {
    const NodeSpec& spec = registry.find(name)->spec;
    const bool known = std::find(order.begin(), order.end(), spec.categoryName()) != order.end();
    byCategory[known ? spec.categoryName() : "other"].push_back(&spec);
  }
  std::ostringstream out;
  out << "<!-- Generated by `pcflow describe --all --format markdown`; do not edit by hand. -->\n";
  out << "# Node reference\n\n";
  out << "Every node type pcflow ships, generated from the schemas the loader validates against. ";
  out << "Lengths accept an absolute value, `N spacing` (multiples of the cloud's mean spacing, see "
         "[attributes.md](attributes.md#spacing)), `N diagonal` (fractions of the bounding-box diagonal) and, "
         "where listed, `auto`.\n";
  for (const auto& category : order) {
    auto found = byCategory.find(category);
    if (found == byCategory.end()) continue;
    out << "\n## " << categoryTitle(category) << "\n";
    for (const NodeSpec* spec : found->second) {
      nodeSectionMarkdown(*spec, 3, out);
      out << "\nPage with an example and its picture: [nodes/" << spec->type() << ".md](nodes/" << spec->type()
          << ".md).\n";
    }
  }
  return out.str();
}

std::string nodePageMarkdown(const NodeSpec& spec, const NodeExample& example) {
  std::ostringstream out;
  out << "<!-- Generated by `pcflow docs`; do not edit by hand. -->\n";
  out << "# " << spec.type() << "\n\n" << spec.summary() << ". " << versionText(spec) << "\n\n";
  out << "![" << spec.type() << ": " << example.caption << "](" << example.picture << ")\n\n";
  out << "*" << example.caption << "* — made by [" << example.file << "](../../" << example.file << "):\n\n";
  out << "```yaml\n" << example.yaml << (example.yaml.ends_with("\n") ? "" : "\n") << "```\n";
  if (!example.command.empty()) out << "\n```sh\n" << example.command << "\n```\n";
  out << "\n## Reference\n";
  nodeSectionMarkdown(spec, 0, out);
  out << "\nAll node types: [nodes.md](../nodes.md).\n";
  return out.str();
}

}  // namespace pcflow
