// What build of pcflow this is: part of every disk-cache namespace, so a
// cache written by another version, compiler or architecture is never read.
#pragma once
#include <string>

namespace pcflow {

struct BuildInfo {
  std::string version;       // pcflow's own version, e.g. "0.1.0"
  std::string compiler;      // e.g. "g++ 12.2.0"
  std::string architecture;  // e.g. "x86_64"
  std::string buildType;     // CMake build type
};

const BuildInfo& buildInfo();

// 16 hex digits naming this build: fingerprintOf(buildInfo(), the XXH3-64
// of the library binary's bytes, as 16 hex digits).
std::string buildFingerprint();
std::string fingerprintOf(const BuildInfo& info, const std::string& libraryHash);

}  // namespace pcflow
