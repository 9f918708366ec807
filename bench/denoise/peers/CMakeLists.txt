# Peer-library harnesses for the denoising benchmark (CGAL, PCL), and the
# dependency-free data tool of their self-check. Standalone project, not part
# of the core build:
#
#   cmake -S bench/denoise/peers -B build-denoise-peers -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-denoise-peers -j2
#
# Each harness is built only when its library is found.
cmake_minimum_required(VERSION 3.16)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL's config warns about non-Release builds; it respects ours.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

project(pcflow_denoise_peers LANGUAGES C CXX)  # C: for MPI::MPI_C, see PCL below

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Release is -O3 -DNDEBUG with GCC/Clang; no -march, as the distribution
# packages of the peers are built for the generic target too.

# --- the self-check's data tool: noisy plane / sphere, RMS distance --------
add_executable(denoise_data denoise_data.cpp)

# --- CGAL: Point_set_processing_3 (jet, bilateral, PCA), with Eigen and TBB --
find_package(CGAL QUIET)
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(TBB QUIET)
if(CGAL_FOUND AND TARGET Eigen3::Eigen AND TARGET TBB::tbb)
  include(CGAL_Eigen3_support)  # CGAL::Eigen3_support, defines CGAL_EIGEN3_ENABLED
  include(CGAL_TBB_support)     # CGAL::TBB_support, defines CGAL_LINKED_WITH_TBB
  add_executable(cgal_denoise cgal_denoise.cpp)
  target_link_libraries(cgal_denoise PRIVATE CGAL::CGAL CGAL::Eigen3_support CGAL::TBB_support TBB::tbb)
  message(STATUS "cgal_denoise: CGAL ${CGAL_VERSION}, Eigen ${Eigen3_VERSION}, TBB ${TBB_VERSION}")
else()
  message(STATUS "cgal_denoise: skipped (CGAL found: ${CGAL_FOUND}, "
                 "Eigen3 found: ${Eigen3_FOUND}, TBB found: ${TBB_FOUND})")
endif()

# --- PCL: surface (MovingLeastSquares), search (KdTree), with OpenMP --------
# PCL's surface component pulls in VTK-dependent parts; Debian's VTK 9.1
# config names MPI::MPI_C without finding MPI itself, so find it first (no
# effect where not needed).
find_package(MPI QUIET COMPONENTS C)
find_package(PCL 1.10 QUIET COMPONENTS common kdtree search surface)
find_package(OpenMP QUIET)
if(PCL_FOUND AND OpenMP_CXX_FOUND)
  add_executable(pcl_denoise pcl_denoise.cpp)
  target_include_directories(pcl_denoise PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(pcl_denoise PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(pcl_denoise PRIVATE ${PCL_LIBRARIES} OpenMP::OpenMP_CXX)
  message(STATUS "pcl_denoise: PCL ${PCL_VERSION}, OpenMP ${OpenMP_CXX_VERSION}")
else()
  message(STATUS "pcl_denoise: skipped (PCL found: ${PCL_FOUND}, OpenMP found: ${OpenMP_CXX_FOUND})")
endif()
