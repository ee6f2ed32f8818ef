# Benchmarks: programs that print their figures; see bench/README.md for the commands and results.
add_subdirectory(camera)
add_subdirectory(compass)
add_subdirectory(world)
add_subdirectory(kernel)
add_subdirectory(slam)
add_subdirectory(radio)
add_subdirectory(recognition)
