#include "pcflow/runtime/run_record.hpp"

namespace pcflow {

const char* outcomeName(NodeOutcome outcome) {
  switch (outcome) {
    case NodeOutcome::computed: return "miss";
    case NodeOutcome::memoryHit: return "hit (memory)";
    case NodeOutcome::diskHit: return "hit (disk)";
    case NodeOutcome::uncached: return "ran (not cached)";
    case NodeOutcome::bound: return "bound";
    case NodeOutcome::notRun: return "not run";
    case NodeOutcome::failed: return "failed";
    case NodeOutcome::cancelled: return "cancelled";
  }
  return "";
}

bool isCacheHit(NodeOutcome outcome) {
  return outcome == NodeOutcome::memoryHit || outcome == NodeOutcome::diskHit;
}

std::string joinNotes(const NodeRecord& record) {
  std::string line;
  for (const auto& [key, value] : record.notes) line += (line.empty() ? "" : "; ") + key + " = " + value;
  return line;
}

}  // namespace pcflow
