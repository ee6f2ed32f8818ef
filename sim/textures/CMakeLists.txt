# Procedural, deterministic textures for smart objects, look-alikes, dummies, floors and walls (OpenCV only).
smartobj_module(sim_textures
  SOURCES texture_painter.cpp smart_textures.cpp material_textures.cpp texture_catalog.cpp
  PUBLIC_LIBS smartobj::core_common opencv_core
  PRIVATE_LIBS opencv_imgproc opencv_imgcodecs)
