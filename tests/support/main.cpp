#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdlib>

// The suite decides for itself when it runs "under CI": `CI=true` forbids
// snapshot writes (docs/snapshots.md), and the tests that check that rule set
// it themselves. A CI=true inherited from the CI machine would otherwise make
// every `snapshot record` in the suite fail.
int main(int argc, char* argv[]) {
  ::unsetenv("CI");
  return Catch::Session().run(argc, argv);
}
