#include "pcflow/runtime/build_info.hpp"

#include <dlfcn.h>
#include <xxhash.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace pcflow {
namespace {

std::string compilerName() {
#if defined(__clang__)
  return "clang++ " __clang_version__;
#elif defined(__GNUC__)
  return "g++ " __VERSION__;
#else
  return "unknown";
#endif
}

std::string architectureName() {
#if defined(__x86_64__)
  return "x86_64";
#elif defined(__aarch64__)
  return "aarch64";
#else
  return "unknown";
#endif
}

std::string hex16(std::uint64_t value) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(value));
  return hex;
}

}  // namespace

const BuildInfo& buildInfo() {
  static const BuildInfo info{PCFLOW_VERSION, compilerName(), architectureName(), PCFLOW_BUILD_TYPE};
  return info;
}

// The bytes of the binary holding this function (libpcflow): any rebuild
// changes them, so the cache never serves results of other pcflow code, even
// when a developer forgets to bump a built-in node's version. A host
// application's own nodes live in its binaries, which this does not cover:
// their version numbers alone tell their results apart (docs/caching.md).
static std::string libraryDigest() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&libraryDigest), &info) || !info.dli_fname) return "unknown";
  std::ifstream in(info.dli_fname, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return hex16(XXH3_64bits(bytes.data(), bytes.size()));
}

std::string fingerprintOf(const BuildInfo& info, const std::string& libraryHash) {
  const std::string text = info.version + '\n' + info.compiler + '\n' + info.architecture + '\n' + info.buildType +
                           '\n' + libraryHash;
  return hex16(XXH3_64bits(text.data(), text.size()));
}

std::string buildFingerprint() {
  static const std::string fingerprint = fingerprintOf(buildInfo(), libraryDigest());
  return fingerprint;
}

}  // namespace pcflow
