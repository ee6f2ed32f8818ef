# Scoring: Cramer-Rao bounds for RSS localisation (known and unknown robot path), NEES and error metrics.
smartobj_module(sim_scoring SOURCES crlb.cpp slam_crlb.cpp consistency.cpp
  PUBLIC_LIBS smartobj::core_common smartobj::core_slam Eigen3::Eigen)
