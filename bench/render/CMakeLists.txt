# The software renderer's timings (bench/render/RESULTS.md): a 1M-point cloud
# must render in under 2 s on one core.
add_executable(pcflow_render_bench render_bench.cpp)
target_link_libraries(pcflow_render_bench PRIVATE pcflow TBB::tbb)
target_compile_options(pcflow_render_bench PRIVATE ${PCFLOW_WARNINGS})
