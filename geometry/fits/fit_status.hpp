// The verdict every fit returns with its estimate (DESIGN.md, "Nodes": each
// estimate carries a status instead of silently returning garbage).
#pragma once
#include <string_view>

namespace pcflow {

enum class FitStatus {
  stable,     // enough well-spread neighbors: the estimate is meaningful
  unstable,   // computed, but from fewer neighbors than the fit needs to be reliable
  undefined,  // no estimate: too few neighbors or a degenerate configuration
};

inline std::string_view fitStatusName(FitStatus status) {
  switch (status) {
    case FitStatus::stable: return "stable";
    case FitStatus::unstable: return "unstable";
    case FitStatus::undefined: return "undefined";
  }
  return "undefined";
}

}  // namespace pcflow
