// What sinks share about the file they write: its folder is created as
// `pcflow run` users expect of an `out/...` path (the loader has checked it
// can be), and `format: auto` reads its extension.
#pragma once
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace pcflow::nodes {

inline void createOutputFolder(const std::filesystem::path& file) {
  const std::filesystem::path folder = file.parent_path();
  if (folder.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw std::runtime_error("cannot create the folder '" + folder.string() + "': " + error.message());
}

// ".PLY" -> ".ply"
inline std::string lowercaseExtension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace pcflow::nodes
