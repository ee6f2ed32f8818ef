# Shared vocabulary of the core: time, poses, random streams. No dependencies.
smartobj_module(core_common SOURCES rng.cpp)
