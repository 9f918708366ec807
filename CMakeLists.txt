cmake_minimum_required(VERSION 3.22)
project(pcflow VERSION 0.1.0 LANGUAGES CXX)

option(PCFLOW_BUILD_TESTS "Build the Catch2 test suite" ON)
option(PCFLOW_BUILD_BENCH "Build the benchmarks in bench/" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CLI11 REQUIRED)
find_package(liblzf REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)

# Sources include each other as "pcflow/<folder>/<file>.hpp", the same path
# they have once installed; the build tree gets that prefix through links.
set(PCFLOW_FOLDERS geometry graph nodes runtime)
set(PCFLOW_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${PCFLOW_INCLUDE_ROOT}/pcflow)
foreach(folder ${PCFLOW_FOLDERS})
  if(NOT EXISTS ${PCFLOW_INCLUDE_ROOT}/pcflow/${folder})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${PCFLOW_INCLUDE_ROOT}/pcflow/${folder} SYMBOLIC)
  endif()
endforeach()

set(PCFLOW_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Wunused -Woverloaded-virtual -Wconversion -Wsign-conversion
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
    # g++ 12 reports std::string concatenation as overlapping memcpy (GCC bug 105651)
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

file(GLOB_RECURSE PCFLOW_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/geometry/*.cpp ${CMAKE_SOURCE_DIR}/graph/*.cpp
  ${CMAKE_SOURCE_DIR}/nodes/*.cpp ${CMAKE_SOURCE_DIR}/runtime/*.cpp)

add_library(pcflow SHARED ${PCFLOW_SOURCES})
add_library(pcflow::pcflow ALIAS pcflow)
target_include_directories(pcflow PUBLIC
  $<BUILD_INTERFACE:${PCFLOW_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The public headers need C++20 (std::span, concepts, defaulted comparisons): say so
# in the exported target, so that consumers compile them as C++20.
target_compile_features(pcflow PUBLIC cxx_std_20)
target_include_directories(pcflow SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(pcflow
  PUBLIC Eigen3::Eigen OpenMeshCore nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb yaml-cpp liblzf::liblzf PkgConfig::XXHASH ${CMAKE_DL_LIBS})
target_compile_options(pcflow PRIVATE ${PCFLOW_WARNINGS})
target_compile_definitions(pcflow PRIVATE
  PCFLOW_VERSION="${PROJECT_VERSION}"
  PCFLOW_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_target_properties(pcflow PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

add_executable(pcflow_cli cli/main.cpp)
file(GLOB PCFLOW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cli/*.cpp)
target_sources(pcflow_cli PRIVATE ${PCFLOW_CLI_SOURCES})
set_target_properties(pcflow_cli PROPERTIES OUTPUT_NAME pcflow
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(pcflow_cli PRIVATE pcflow CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
target_compile_options(pcflow_cli PRIVATE ${PCFLOW_WARNINGS})

# ---- install and the exported CMake package -------------------------------
install(TARGETS pcflow EXPORT pcflowTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS pcflow_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(folder ${PCFLOW_FOLDERS})
  # parallel.hpp (TBB) and node_list.hpp (built-in registration) are internal
  install(DIRECTORY ${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcflow/${folder}
    FILES_MATCHING PATTERN "*.hpp" PATTERN "parallel.hpp" EXCLUDE PATTERN "node_list.hpp" EXCLUDE)
endforeach()
install(EXPORT pcflowTargets NAMESPACE pcflow:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcflow)
configure_package_config_file(cmake/pcflowConfig.cmake.in
  ${CMAKE_BINARY_DIR}/pcflowConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcflow)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/pcflowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/pcflowConfig.cmake ${CMAKE_BINARY_DIR}/pcflowConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcflow)

if(PCFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PCFLOW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
