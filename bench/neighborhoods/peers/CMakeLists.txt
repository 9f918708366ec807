# Peer-library harnesses for the neighborhoods benchmark (CGAL, PCL; Open3D
# is a Python script beside this file). Standalone project:
#
#   cmake -S bench/neighborhoods/peers -B build-peers -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-peers -j2
#
# Each harness is built only when its library is found.
cmake_minimum_required(VERSION 3.16)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL's config warns about non-Release builds; it respects ours.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

project(pcflow_neighborhoods_peers LANGUAGES C CXX)  # C: for MPI::MPI_C, see PCL below

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Release is -O3 -DNDEBUG with GCC/Clang; no -march, as the distribution
# packages of the peers are built for the generic target too.

# --- CGAL: Spatial_searching + Point_set_processing_3, with Eigen and TBB ---
find_package(CGAL QUIET)
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(TBB QUIET)
if(CGAL_FOUND AND TARGET Eigen3::Eigen AND TARGET TBB::tbb)
  include(CGAL_Eigen3_support)  # CGAL::Eigen3_support, defines CGAL_EIGEN3_ENABLED
  include(CGAL_TBB_support)     # CGAL::TBB_support, defines CGAL_LINKED_WITH_TBB
  add_executable(cgal_neighborhoods cgal_neighborhoods.cpp)
  target_link_libraries(cgal_neighborhoods PRIVATE CGAL::CGAL CGAL::Eigen3_support CGAL::TBB_support TBB::tbb)
  message(STATUS "cgal_neighborhoods: CGAL ${CGAL_VERSION}, Eigen ${Eigen3_VERSION}, TBB ${TBB_VERSION}")
else()
  message(STATUS "cgal_neighborhoods: skipped (CGAL found: ${CGAL_FOUND}, "
                 "Eigen3 found: ${Eigen3_FOUND}, TBB found: ${TBB_FOUND})")
endif()

# --- PCL: kdtree (FLANN) + features (NormalEstimationOMP), with OpenMP ------
# PCL's features component pulls in its 2d component, whose optional VTK
# dependency is looked for too; Debian's VTK 9.1 config names MPI::MPI_C
# without finding MPI itself, so find it first (no effect where not needed).
find_package(MPI QUIET COMPONENTS C)
find_package(PCL 1.10 QUIET COMPONENTS common kdtree search features)
find_package(OpenMP QUIET)
if(PCL_FOUND AND OpenMP_CXX_FOUND)
  add_executable(pcl_neighborhoods pcl_neighborhoods.cpp)
  target_include_directories(pcl_neighborhoods PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(pcl_neighborhoods PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(pcl_neighborhoods PRIVATE ${PCL_LIBRARIES} OpenMP::OpenMP_CXX)
  message(STATUS "pcl_neighborhoods: PCL ${PCL_VERSION}, OpenMP ${OpenMP_CXX_VERSION}")
else()
  message(STATUS "pcl_neighborhoods: skipped (PCL found: ${PCL_FOUND}, OpenMP found: ${OpenMP_CXX_FOUND})")
endif()
