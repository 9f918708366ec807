#include "pcflow/runtime/build_info.hpp"

#include <xxhash.h>

#include <cstdio>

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

std::string buildFingerprint() {
  const BuildInfo& info = buildInfo();
  const std::string text =
      info.version + '\n' + info.compiler + '\n' + info.architecture + '\n' + info.buildType;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(XXH3_64bits(text.data(), text.size())));
  return hex;
}

}  // namespace pcflow
