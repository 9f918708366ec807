# CGAL peer of the scale-space meshing benchmark (Open3D's is the Python
# script beside this file). Standalone project, not part of the core build:
#
#   cmake -S bench/scale-space/peers -B build-scale-space-peers -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-scale-space-peers -j2
#
# Built only when CGAL (with TBB) is found.
cmake_minimum_required(VERSION 3.16)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL's config warns about non-Release builds; it respects ours.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

project(pcflow_scale_space_peers LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Release is -O3 -DNDEBUG with GCC/Clang; no -march, as the distribution
# packages of the peers are built for the generic target too.

# --- CGAL: Scale_space_reconstruction_3 (its smoother runs on TBB), Eigen ----
find_package(CGAL QUIET)
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(TBB QUIET)
if(CGAL_FOUND AND TARGET Eigen3::Eigen AND TARGET TBB::tbb)
  include(CGAL_Eigen3_support)  # CGAL::Eigen3_support: the smoother's PCA
  include(CGAL_TBB_support)     # CGAL::TBB_support, defines CGAL_LINKED_WITH_TBB
  add_executable(cgal_scale_space cgal_scale_space.cpp)
  target_link_libraries(cgal_scale_space PRIVATE CGAL::CGAL CGAL::Eigen3_support CGAL::TBB_support TBB::tbb)
  message(STATUS "cgal_scale_space: CGAL ${CGAL_VERSION}, Eigen ${Eigen3_VERSION}, TBB ${TBB_VERSION}")
else()
  message(STATUS "cgal_scale_space: skipped (CGAL found: ${CGAL_FOUND}, "
                 "Eigen3 found: ${Eigen3_FOUND}, TBB found: ${TBB_FOUND})")
endif()
