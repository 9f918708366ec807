// Sinks create the folder they write into, as `pcflow run` users expect of
// an `out/...` path; the loader has already checked it can be created.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace pcflow::nodes {

inline void createOutputFolder(const std::filesystem::path& file) {
  const std::filesystem::path folder = file.parent_path();
  if (folder.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw std::runtime_error("cannot create the folder '" + folder.string() + "': " + error.message());
}

}  // namespace pcflow::nodes
