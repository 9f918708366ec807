# pcflow's side of the denoising benchmark (README.md here): the harness with
# the peers' command line, and the data/scoring tool. The peers' harnesses are
# a separate project in peers/, so the core build never needs CGAL or PCL.
add_executable(pcflow_denoise pcflow_denoise.cpp)
target_link_libraries(pcflow_denoise PRIVATE pcflow TBB::tbb)
target_compile_options(pcflow_denoise PRIVATE ${PCFLOW_WARNINGS})

add_executable(denoise_score denoise_score.cpp)
target_link_libraries(denoise_score PRIVATE pcflow)
target_compile_options(denoise_score PRIVATE ${PCFLOW_WARNINGS})
