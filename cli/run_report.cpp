#include "run_report.hpp"

#include "pcflow/graph/table.hpp"
#include "pcflow/runtime/progress_printers.hpp"

namespace pcflow::cli {

void printPlan(const Pipeline& pipeline, std::ostream& out) {
  out << "pipeline " << pipeline.name << ": " << pipeline.nodes.size() << " nodes, run order:\n";
  for (const auto& node : pipeline.nodes) {
    out << "  " << node.id << " (" << node.spec().type() << ")";
    std::string from;
    for (const auto& [port, wires] : node.inputs)
      for (const auto& wire : wires) from += (from.empty() ? "" : ", ") + port + " <- " + wire.node + "." + wire.port;
    if (!from.empty()) out << "  [" << from << "]";
    out << '\n';
  }
}

namespace {

bool isRead(const Pipeline& pipeline, const std::string& node, const std::string& port) {
  for (const auto& consumer : pipeline.nodes)
    for (const auto& [input, wires] : consumer.inputs)
      for (const auto& wire : wires)
        if (wire.node == node && wire.port == port) return true;
  return false;
}

void printTable(const Pipeline& pipeline, const RunResult& result, const std::string& node, const std::string& port,
                std::ostream& out) {
  if (!result.hasOutput(node, port) || !result.output(node, port).is<Table>()) return;
  const PipelineNode& producer = pipeline.node(node);
  const std::string label = producer.spec().outputs().size() > 1 ? node + "." + port : node;
  out << '\n' << label << " (" << producer.spec().type() << "):\n\n"
      << formatTable(result.output(node, port).as<Table>(), TableFormat::markdown);
}

}  // namespace

void printResultTables(const Pipeline& pipeline, const RunResult& result, std::ostream& out) {
  // in run order: each node's unread tables, then the tables each sink reads
  for (const auto& node : pipeline.nodes) {
    for (const auto& port : node.spec().outputs())
      if (!isRead(pipeline, node.id, port.name)) printTable(pipeline, result, node.id, port.name, out);
    if (!node.spec().isSink()) continue;
    for (const auto& [port, wires] : node.inputs)
      for (const auto& wire : wires) printTable(pipeline, result, wire.node, wire.port, out);
  }
}

void printExplain(const Pipeline& pipeline, const RunResult& result, std::ostream& out) {
  Table table({"node", "type", "cache", "key", "time", "bytes", "notes"});
  std::size_t hits = 0;
  for (const auto& record : result.records()) {
    std::string notes = joinNotes(record);
    for (const auto& warning : record.warnings) notes += (notes.empty() ? "" : "; ") + ("warning: " + warning);
    hits += isCacheHit(record.outcome);
    table.addRow({record.id, record.type, std::string(outcomeName(record.outcome)), record.key.hex().substr(0, 12),
                  formatSeconds(record.seconds), formatBytes(record.bytes), notes});
  }
  out << "\nexplain " << pipeline.name << ": " << hits << " of " << result.records().size() << " nodes from the cache\n\n"
      << formatTable(table, TableFormat::markdown);
}

void printWarnings(const RunResult& result, std::ostream& out) {
  for (const auto& record : result.records())
    for (const auto& warning : record.warnings) out << "warning: " << record.id << ": " << warning << '\n';
}

}  // namespace pcflow::cli
