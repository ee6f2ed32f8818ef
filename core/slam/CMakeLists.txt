# Range-only SLAM (PAPER.md 3.1-3.2): EKF, particle-filter delayed initialisation, trilateration baseline,
# the replay log. Depends on Eigen and core/common, core/ports, core/ranging only (the architecture rule).
smartobj_module(core_slam
  SOURCES motion_model.cpp odometry_bias.cpp measurement_model.cpp ekf_slam.cpp innovation_monitor.cpp likelihood_grid.cpp ring_particle_filter.cpp trilateration.cpp inferred_bounds.cpp replay_assumptions.cpp
          rssi_median_filter.cpp range_only_slam.cpp replay_log.cpp replay_meta.cpp replay_run.cpp mote_table.cpp
          ring_estimate.cpp ring_recovery.cpp packet_likelihood.cpp
          pose_consistency_monitor.cpp robot_relocaliser.cpp range_only_slam_relocalisation.cpp
  PUBLIC_LIBS smartobj::core_ranging smartobj::core_ports smartobj::core_common Eigen3::Eigen)
