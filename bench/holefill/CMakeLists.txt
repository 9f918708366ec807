# pcflow's side of the hole-filling benchmark (README.md here): the tool that
# cuts the holes and scores every method's filled points. pcflow itself runs
# through `pcflow run pipelines/fill-holes.yaml`; the PCL peer is in peers/,
# a separate project, so the core build never needs PCL.
add_executable(hole_bench hole_bench.cpp)
target_link_libraries(hole_bench PRIVATE pcflow)
target_compile_options(hole_bench PRIVATE ${PCFLOW_WARNINGS})
