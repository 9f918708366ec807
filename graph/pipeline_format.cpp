#include "pcflow/graph/pipeline_format.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace pcflow {
namespace {

std::string scalar(const std::string& text) {
  YAML::Emitter out;
  out << text;
  return out.c_str();
}

// A YAML value as it must be written inside { } or [ ]. The loader keeps
// values as block-context YAML, where `${k}` and `a, b` are plain scalars;
// pasted into a flow mapping they break the file (`{ n: ${k} }` does not
// parse). The emitter quotes by flow rules only inside a flow collection, so
// the value is emitted as the one item of a flow sequence, brackets dropped.
std::string flowValue(const YAML::Node& value) {
  YAML::Emitter out;
  out << YAML::Flow << YAML::BeginSeq << value << YAML::EndSeq;
  const std::string text = out.c_str();
  return text.substr(1, text.size() - 2);
}
std::string flowValue(const std::string& yamlText) { return flowValue(YAML::Load(yamlText)); }

// Comments by the anchor they precede: the first parameter or node whose
// line comes after them (-1: after everything).
struct CommentPlacement {
  std::vector<std::string> top;
  std::map<int, std::vector<std::string>> byLine;
  std::vector<std::string> end;
};

CommentPlacement placeComments(const Pipeline& pipeline) {
  std::vector<int> anchors;
  for (const auto& param : pipeline.params) anchors.push_back(param.where.line);
  for (const auto& node : pipeline.nodes) anchors.push_back(node.where.line);
  std::sort(anchors.begin(), anchors.end());
  const int firstNode = [&] {
    int first = 0;
    for (const auto& node : pipeline.nodes)
      if (!first || node.where.line < first) first = node.where.line;
    return first;
  }();
  const int firstParam = pipeline.params.empty() ? firstNode : pipeline.params.front().where.line;
  CommentPlacement placement;
  for (const auto& [line, text] : pipeline.comments) {
    auto next = std::upper_bound(anchors.begin(), anchors.end(), line);
    if (next == anchors.end()) {
      placement.end.push_back(text);
    } else if (*next == anchors.front() && (*next == firstParam || *next == firstNode) && line < firstParam - 1 &&
               line < firstNode - 1) {
      placement.top.push_back(text);  // a header comment, before the sections
    } else {
      placement.byLine[*next].push_back(text);
    }
  }
  return placement;
}

void writeComments(std::ostringstream& out, const std::vector<std::string>& comments, const std::string& indent) {
  for (const auto& comment : comments) out << indent << comment << '\n';
}

}  // namespace

std::string formatPipeline(const Pipeline& pipeline) {
  const CommentPlacement comments = placeComments(pipeline);
  std::ostringstream out;
  writeComments(out, comments.top, "");
  out << "pcflow: 1\n";
  if (pipeline.nameWritten) out << "name: " << scalar(pipeline.name) << '\n';
  if (!pipeline.description.empty()) out << "description: " << scalar(pipeline.description) << '\n';
  auto commentsAt = [&](int line) -> const std::vector<std::string>* {
    auto found = comments.byLine.find(line);
    return found == comments.byLine.end() ? nullptr : &found->second;
  };
  if (!pipeline.params.empty()) {
    out << "params:\n";
    for (const auto& param : pipeline.params) {
      if (auto* before = commentsAt(param.where.line)) writeComments(out, *before, "  ");
      out << "  " << param.name << ": {";
      std::string separator = " ";
      if (param.defaultText) {
        out << separator << "default: " << flowValue(*param.defaultText);
        separator = ", ";
      }
      if (!param.doc.empty()) out << separator << "doc: " << flowValue(YAML::Node(param.doc));
      out << " }\n";
    }
  }
  out << "nodes:\n";
  for (const auto& id : pipeline.fileOrder) {
    const PipelineNode& node = pipeline.node(id);
    if (auto* before = commentsAt(node.where.line)) writeComments(out, *before, "  ");
    out << "  " << node.id << ":\n";
    out << "    type: " << node.spec().type() << '\n';
    if (!node.doc.empty()) out << "    doc: " << scalar(node.doc) << '\n';
    if (!node.inputs.empty()) {
      out << "    in: {";
      std::string separator = " ";
      // ports in the schema's order
      for (const auto& port : node.spec().inputs()) {
        auto wires = node.inputs.find(port.name);
        if (wires == node.inputs.end()) continue;
        out << separator << port.name << ": ";
        if (port.options.multiple) {
          out << '[';
          for (std::size_t w = 0; w < wires->second.size(); ++w) out << (w ? ", " : "") << wires->second[w].written;
          out << ']';
        } else {
          out << wires->second.front().written;
        }
        separator = ", ";
      }
      out << " }\n";
    }
    if (!node.writtenParams.empty()) {
      out << "    params: {";
      std::string separator = " ";
      for (const auto& [name, text] : node.writtenParams) {
        out << separator << name << ": " << flowValue(text);
        separator = ", ";
      }
      out << " }\n";
    }
  }
  writeComments(out, comments.end, "");
  return out.str();
}

namespace {

// Key parameters of a node as "name=value" lines: those written in the file.
std::vector<std::string> paramLines(const PipelineNode& node) {
  std::vector<std::string> lines;
  for (const auto& [name, text] : node.writtenParams) lines.push_back(name + "=" + text);
  return lines;
}

std::string escapeDot(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string pipelineToDot(const Pipeline& pipeline, const std::map<std::string, NodeDecoration>& decorations) {
  std::ostringstream out;
  out << "digraph \"" << escapeDot(pipeline.name) << "\" {\n"
      << "  rankdir=LR;\n  node [shape=box, style=\"rounded,filled\", fillcolor=\"white\", fontname=\"Helvetica\"];\n";
  for (const auto& node : pipeline.nodes) {
    std::string label = node.id + "\\n" + node.spec().type();
    for (const auto& line : paramLines(node)) label += "\\n" + escapeDot(line);
    std::string fill;
    if (auto decoration = decorations.find(node.id); decoration != decorations.end()) {
      if (!decoration->second.note.empty()) label += "\\n" + escapeDot(decoration->second.note);
      fill = ", fillcolor=\"" + escapeDot(decoration->second.fill) + "\"";
    }
    out << "  \"" << escapeDot(node.id) << "\" [label=\"" << label << "\"" << fill << "];\n";
  }
  for (const auto& node : pipeline.nodes)
    for (const auto& [port, wires] : node.inputs)
      for (const auto& wire : wires)
        out << "  \"" << escapeDot(wire.node) << "\" -> \"" << escapeDot(node.id) << "\" [label=\""
            << escapeDot(wire.port == port ? port : wire.port + " -> " + port) << "\"];\n";
  out << "}\n";
  return out.str();
}

std::string pipelineToMermaid(const Pipeline& pipeline) {
  // Mermaid ids by position: node ids may hold '-' or be Mermaid keywords (`end`)
  std::map<std::string, std::string> ids;
  for (std::size_t i = 0; i < pipeline.nodes.size(); ++i) ids[pipeline.nodes[i].id] = "n" + std::to_string(i);
  auto idOf = [&](const std::string& id) { return ids.at(id); };
  auto quote = [](const std::string& text) {
    std::string out;
    for (char c : text) out += c == '"' ? std::string("#quot;") : std::string(1, c);
    return out;
  };
  std::ostringstream out;
  out << "flowchart LR\n";
  for (const auto& node : pipeline.nodes) {
    std::string label = node.id + "<br/>" + node.spec().type();
    for (const auto& line : paramLines(node)) label += "<br/>" + line;
    out << "  " << idOf(node.id) << "[\"" << quote(label) << "\"]\n";
  }
  for (const auto& node : pipeline.nodes)
    for (const auto& [port, wires] : node.inputs)
      for (const auto& wire : wires)
        out << "  " << idOf(wire.node) << " -->|" << quote(wire.port == port ? port : wire.port + " -> " + port) << "| "
            << idOf(node.id) << '\n';
  return out.str();
}

}  // namespace pcflow
