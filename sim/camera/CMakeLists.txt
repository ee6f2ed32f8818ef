# Camera: OSMesa (software GL, no display) rendering of the scene, motion blur over the exposure from the
# pose history, sensor noise and exposure policy; frames go to the core through core::ports::Camera.
smartobj_module(sim_camera
  SOURCES camera_config.cpp scene.cpp gl_geometry.cpp scene_renderer.cpp sensor_model.cpp distortion.cpp
          simulated_camera.cpp reference_views.cpp frame_output.cpp
          camera_port.cpp
  PUBLIC_LIBS smartobj::core_common smartobj::core_ports smartobj::sim_kernel opencv_core opencv_videoio
  PRIVATE_LIBS smartobj::sim_textures opencv_imgproc opencv_imgcodecs PkgConfig::OSMesa)
# The sensor's per-pixel loop vectorises only if float compares may not trap and sqrt sets no errno;
# IEEE results are unchanged (this is not -ffast-math).
set_source_files_properties(sensor_model.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
