// Rendering dot text with Graphviz's `dot` (Debian package graphviz).
#pragma once
#include <string>

namespace pcflow::cli {

// The picture `dot -T<format>` makes of `dot` text ("svg" or "png").
// std::runtime_error naming the package when `dot` is not installed, or
// with dot's message when it fails.
std::string runGraphviz(const std::string& dot, const std::string& format);

}  // namespace pcflow::cli
