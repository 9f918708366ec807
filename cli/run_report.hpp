// What `pcflow run` prints after (or instead of) a run.
#pragma once
#include <ostream>

#include "pcflow/graph/pipeline.hpp"
#include "pcflow/runtime/runtime.hpp"

namespace pcflow::cli {

// --dry-run: the nodes in run order with their wiring.
void printPlan(const Pipeline& pipeline, std::ostream& out);
// Every table that reaches a sink, and every table no node reads (a
// Compare with no WriteTable after it), as Markdown, in run order.
void printResultTables(const Pipeline& pipeline, const RunResult& result, std::ostream& out);
// --explain: cache outcome, key, time, bytes and notes per node.
void printExplain(const Pipeline& pipeline, const RunResult& result, std::ostream& out);
void printWarnings(const RunResult& result, std::ostream& out);

}  // namespace pcflow::cli
