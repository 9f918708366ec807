# pcflow's harness of the neighborhood benchmark (README.md here; the peers'
# harnesses are a separate project in peers/, so the core build never needs
# CGAL, PCL or Open3D).
add_executable(pcflow_neighborhoods pcflow_neighborhoods.cpp)
target_link_libraries(pcflow_neighborhoods PRIVATE pcflow TBB::tbb)
target_compile_options(pcflow_neighborhoods PRIVATE ${PCFLOW_WARNINGS})
