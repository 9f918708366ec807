add_subdirectory(neighborhoods)
add_subdirectory(render)
