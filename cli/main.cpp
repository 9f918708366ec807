#include <cstdio>

#include "pcflow/runtime/build_info.hpp"

int main() {
  std::printf("pcflow %s\n", pcflow::buildInfo().version.c_str());
  return 0;
}
