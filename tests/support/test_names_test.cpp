// ctest runs each Catch2 test case by name (catch_discover_tests): a name
// with ';' or unbalanced brackets is split or merged by CMake's list
// syntax, and a name starting with '-' is read as an option, so those tests
// would silently not run.
#include <catch2/catch.hpp>

TEST_CASE("every test case name is safe for catch_discover_tests", "[support]") {
  for (const auto& test : Catch::getRegistryHub().getTestCaseRegistry().getAllTests()) {
    const std::string& name = test.getTestCaseInfo().name;
    INFO(name);
    CHECK(name.find(';') == std::string::npos);
    CHECK(std::count(name.begin(), name.end(), '[') == std::count(name.begin(), name.end(), ']'));
    CHECK(name.front() != '-');
  }
}
