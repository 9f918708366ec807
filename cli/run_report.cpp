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

void printResultTables(const Pipeline& pipeline, const RunResult& result, std::ostream& out) {
  for (const auto& node : pipeline.nodes) {
    if (!node.spec().isSink()) continue;
    for (const auto& [port, wires] : node.inputs)
      for (const auto& wire : wires) {
        if (!result.hasOutput(wire.node, wire.port) || !result.output(wire.node, wire.port).is<Table>()) continue;
        const PipelineNode& producer = pipeline.node(wire.node);
        out << '\n' << wire.node << " (" << producer.spec().type() << "):\n\n"
            << formatTable(result.output(wire.node, wire.port).as<Table>(), TableFormat::markdown);
      }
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
