# pcflow's side of the scale-space meshing benchmark (README.md here): the
# data and scoring tool (pcflow itself runs through `pcflow run` on the
# pipelines; the peers, CGAL and Open3D, are in peers/, a separate project,
# so the core build never needs them), and the paper's Figure 2 harness.
add_executable(mesh_score mesh_score.cpp)
target_link_libraries(mesh_score PRIVATE pcflow)
target_compile_options(mesh_score PRIVATE ${PCFLOW_WARNINGS})

add_executable(curvature_scale_space curvature_scale_space.cpp)
target_link_libraries(curvature_scale_space PRIVATE pcflow)
target_compile_options(curvature_scale_space PRIVATE ${PCFLOW_WARNINGS})
