#include "pcflow/runtime/build_info.hpp"

#include <dlfcn.h>
#include <xxhash.h>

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

}  // namespace

const BuildInfo& buildInfo() {
  static const BuildInfo info{PCFLOW_VERSION, compilerName(), architectureName(), PCFLOW_BUILD_TYPE};
  return info;
}

// The bytes of the binary holding this function (libpcflow): any rebuild
// changes them, so a cache never serves results of other code, even when a
// developer forgets to bump a node's version.
static std::string libraryDigest() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&libraryDigest), &info) || !info.dli_fname) return "unknown";
  std::ifstream in(info.dli_fname, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(XXH3_64bits(bytes.data(), bytes.size())));
  return hex;
}

std::string buildFingerprint() {
  static const std::string fingerprint = [] {
    const BuildInfo& info = buildInfo();
    const std::string text = info.version + '\n' + info.compiler + '\n' + info.architecture + '\n' + info.buildType +
                             '\n' + libraryDigest();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(XXH3_64bits(text.data(), text.size())));
    return std::string(hex);
  }();
  return fingerprint;
}

}  // namespace pcflow
