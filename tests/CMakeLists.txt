# Tests mirror the source tree.
add_subdirectory(core/common)
add_subdirectory(core/robot)
add_subdirectory(sim/kernel)
add_subdirectory(sim/textures)
add_subdirectory(sim/camera)
add_subdirectory(core/protocol)
add_subdirectory(sim/world)
add_subdirectory(sim/radio)
