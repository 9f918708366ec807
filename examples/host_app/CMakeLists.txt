# A host application embedding pcflow, built against an installed pcflow
# (see README.md). It is its own project: nothing here reaches into the
# pcflow source or build tree.
cmake_minimum_required(VERSION 3.22)
project(pcflow_host_app LANGUAGES CXX)

find_package(pcflow 0.1 REQUIRED)
message(STATUS "pcflow ${pcflow_VERSION}: ${pcflow_DIR}")

# pcflow::pcflow brings its headers, C++20 and its public dependencies
# (Eigen, OpenMesh, nlohmann-json). It needs no run-time setup either: CMake
# records the folder of every library linked from outside this build tree,
# libpcflow.so's included, in the executable's build RPATH, so host_app runs
# without LD_LIBRARY_PATH.
add_executable(host_app main.cpp)
target_compile_features(host_app PRIVATE cxx_std_20)  # main.cpp's own designated initializers
set_target_properties(host_app PROPERTIES CXX_EXTENSIONS OFF)
target_link_libraries(host_app PRIVATE pcflow::pcflow)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(host_app PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion)
endif()
