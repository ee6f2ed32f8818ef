# Vision: MoBIF-style blur-robust features, OpenCV baselines, descriptor clouds and their mote blocks,
# ratio-test matching with geometric verification, and the object recogniser. OpenCV + core only.
smartobj_module(core_vision
  SOURCES input_check.cpp opencv_extractors.cpp blur_cepstrum.cpp blur_psf.cpp mobif.cpp descriptor_cloud.cpp cloud_block.cpp matcher.cpp
          geometric_check.cpp recogniser.cpp floor_compass.cpp describe.cpp
  PUBLIC_LIBS smartobj::core_common smartobj::core_ports opencv_core opencv_imgproc opencv_features2d opencv_flann
              opencv_calib3d)
