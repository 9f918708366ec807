// What happened to each node of a run: the rows of `pcflow run --explain`.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "pcflow/graph/digest.hpp"

namespace pcflow {

enum class NodeOutcome {
  computed,     // ran (a cache miss)
  memoryHit,    // outputs from the in-memory cache
  diskHit,      // outputs from the on-disk cache
  uncached,     // ran: the node is nondeterministic, or caching is off
  bound,        // outputs given by the host application
  notRun,       // a sink left out (snapshot checks), or skipped after a failure elsewhere
  failed,
  cancelled,
};

const char* outcomeName(NodeOutcome outcome);  // "miss", "hit (memory)", ...
bool isCacheHit(NodeOutcome outcome);

struct NodeRecord {
  std::string id;
  std::string type;
  NodeOutcome outcome = NodeOutcome::notRun;
  Digest key;
  double seconds = 0;     // wall time of the node's own work (or of the cache load)
  std::size_t bytes = 0;  // in-memory size of its outputs
  std::vector<std::pair<std::string, std::string>> notes;
  std::vector<std::string> warnings;
  std::string error;      // for failed nodes
};

// The notes as one line, "key = value; key = value" ("" when none).
std::string joinNotes(const NodeRecord& record);

}  // namespace pcflow
