// One spelling per file, for telling whether two paths name the same file.
#pragma once
#include <filesystem>
#include <system_error>

namespace pcflow {

// The directory entry `path` names: absolute (relative paths start from the
// working directory, as the nodes read and write them), its folder with
// symbolic links resolved where it exists ("link/x.ply" with link -> out is
// "/cwd/out/x.ply", and "link/../x.ply" is the entry the system reaches, not
// "/cwd/x.ply"), lexically normal beyond. The name itself is kept, link or
// not: a write replaces that entry (rename), and an output need not exist.
inline std::filesystem::path absoluteNormalPath(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  if (error) return path.lexically_normal();
  const fs::path name = absolute.filename();
  const bool plainName = !name.empty() && name != "." && name != "..";
  const fs::path resolved = fs::weakly_canonical(plainName ? absolute.parent_path() : absolute, error);
  if (error) return absolute.lexically_normal();
  return plainName ? resolved / name : resolved;
}

// The file a read of `path` opens: absoluteNormalPath with every link
// resolved, the name's too.
inline std::filesystem::path resolvedPath(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(absoluteNormalPath(path), error);
  return error ? absoluteNormalPath(path) : resolved;
}

}  // namespace pcflow
