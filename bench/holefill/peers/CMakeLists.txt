# PCL peer of the hole-filling benchmark (Open3D's is bench/scale-space's
# open3d_mesh.py). Standalone project, not part of the core build:
#
#   cmake -S bench/holefill/peers -B build-holefill-peers -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-holefill-peers -j2
#
# Built only when PCL's surface module is found (Debian: libpcl-dev).
cmake_minimum_required(VERSION 3.16)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

project(pcflow_holefill_peers LANGUAGES C CXX)  # C: for FindMPI below

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Debian's PCL config loads VTK, whose VTK::mpi target needs MPI::MPI_C defined first.
find_package(MPI QUIET COMPONENTS C)
find_package(PCL 1.10 QUIET COMPONENTS common search surface)
if(PCL_FOUND)
  add_executable(pcl_mls_upsample pcl_mls_upsample.cpp)
  target_include_directories(pcl_mls_upsample PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(pcl_mls_upsample PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(pcl_mls_upsample PRIVATE ${PCL_LIBRARIES})
  message(STATUS "pcl_mls_upsample: PCL ${PCL_VERSION}")
else()
  message(STATUS "pcl_mls_upsample: skipped (PCL with common, search and surface not found)")
endif()
