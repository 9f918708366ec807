// A node's cache key (Bazel's action key, Nuke's per-node hash): XXH3-128 of
// the node type, its implementation version, its canonical typed parameters
// with defaults filled in, and the digests of its input values. Node ids,
// thread counts and progress settings are not part of it; files a node reads
// enter by content, not by name; files it writes by their absolute, normal
// path (the file this run would write, wherever it runs from).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "pcflow/graph/pipeline.hpp"
#include "pcflow/runtime/file_digests.hpp"

namespace pcflow {

using InputDigests = std::map<std::string, std::vector<Digest>, std::less<>>;

// The parameters in canonical JSON; read files (and those each brings along,
// Param::alsoReads) appear as their content digest ("missing" when
// unreadable, so the node runs and reports why), written files as their
// absolute, normal path.
std::string canonicalParams(const PipelineNode& node, FileDigests& files);

Digest nodeKey(const PipelineNode& node, const InputDigests& inputs, FileDigests& files);

}  // namespace pcflow
