# Scoring: Cramer-Rao bound for RSS localisation, NEES and error metrics (Eigen + core/common only).
smartobj_module(sim_scoring SOURCES crlb.cpp consistency.cpp PUBLIC_LIBS smartobj::core_common Eigen3::Eigen)
