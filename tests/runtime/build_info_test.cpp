#include <catch2/catch.hpp>

#include "pcflow/runtime/build_info.hpp"

TEST_CASE("build fingerprint is 16 hex digits and stable", "[runtime]") {
  const std::string fingerprint = pcflow::buildFingerprint();
  REQUIRE(fingerprint.size() == 16);
  CHECK(fingerprint.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(fingerprint == pcflow::buildFingerprint());
  CHECK_FALSE(pcflow::buildInfo().version.empty());
}
