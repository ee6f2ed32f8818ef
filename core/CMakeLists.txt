# core/: the robot-and-mote software. Links Eigen and OpenCV only, never anything of sim/.
add_subdirectory(common)
add_subdirectory(ports)
add_subdirectory(robot)
add_subdirectory(protocol)
add_subdirectory(ranging)
add_subdirectory(slam)
add_subdirectory(vision)
add_subdirectory(mote)
