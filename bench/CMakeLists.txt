add_subdirectory(neighborhoods)
add_subdirectory(render)
add_subdirectory(denoise)
add_subdirectory(scale-space)
