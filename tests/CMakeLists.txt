find_package(Catch2 2.13 REQUIRED)
include(Catch)

file(GLOB_RECURSE PCFLOW_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(pcflow_tests ${PCFLOW_TEST_SOURCES})
target_link_libraries(pcflow_tests PRIVATE pcflow Catch2::Catch2 TBB::tbb nlohmann_json::nlohmann_json yaml-cpp liblzf::liblzf)
# png_test writes grey, palette and 16-bit PNGs with libpng to test readPng on them.
target_link_libraries(pcflow_tests PRIVATE PNG::PNG)
target_include_directories(pcflow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
target_include_directories(pcflow_tests SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_compile_options(pcflow_tests PRIVATE ${PCFLOW_WARNINGS} -Wno-conversion -Wno-sign-conversion -Wno-double-promotion)

# ../shared/data holds the real scans; a fresh clone has none, so tests that
# need them skip (ctest shows them as skipped, exit code 4) with a message.
set(PCFLOW_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Folder with the shared real scans")
target_compile_definitions(pcflow_tests PRIVATE
  PCFLOW_DEFAULT_DATA_DIR="${PCFLOW_DATA_DIR}"
  PCFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PCFLOW_BINARY_DIR="${CMAKE_BINARY_DIR}"
  PCFLOW_CLI_PATH="$<TARGET_FILE:pcflow_cli>")
add_dependencies(pcflow_tests pcflow_cli)

catch_discover_tests(pcflow_tests
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES SKIP_RETURN_CODE 4 ENVIRONMENT PCFLOW_SKIP_EXIT_CODE=4)
