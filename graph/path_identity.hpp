// One spelling per file, for telling whether two paths name the same file:
// absolute (relative paths start from the working directory, as the nodes
// read and write them) and lexically normal ("out/./a/../x.ply" ->
// "/cwd/out/x.ply"). Symbolic links are not resolved: an output need not
// exist yet.
#pragma once
#include <filesystem>
#include <system_error>

namespace pcflow {

inline std::filesystem::path absoluteNormalPath(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(path, error);
  return (error ? path : absolute).lexically_normal();
}

}  // namespace pcflow
