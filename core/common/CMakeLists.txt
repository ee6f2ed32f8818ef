# Shared vocabulary of the core: time, poses, random streams, the normal quantile. No dependencies.
smartobj_module(core_common SOURCES rng.cpp normal_quantile.cpp did_you_mean.cpp config_text.cpp)
