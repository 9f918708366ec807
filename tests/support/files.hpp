// Scratch folders and whole-file reads and writes for tests.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace pcflow::test {

// A fresh, empty folder under the system temp folder, removed with its
// content at destruction (permissions restored first, for tests that take
// them away).
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Names in the folder, hidden ones (temp files) included.
  std::vector<std::string> entries() const;

 private:
  std::filesystem::path path_;
};

// Byte for byte; throws std::runtime_error when the file cannot be written.
void writeFile(const std::filesystem::path& file, const std::string& bytes);
// The whole file; empty when it cannot be read.
std::string readFile(const std::filesystem::path& file);

}  // namespace pcflow::test
