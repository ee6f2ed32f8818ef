# sim/: the co-simulator that hosts core/ and plays the world, the radio and the camera.
add_subdirectory(kernel)
add_subdirectory(textures)
add_subdirectory(camera)
add_subdirectory(scenario)
add_subdirectory(world)
add_subdirectory(radio)
add_subdirectory(scoring)
