smartobj_test(core_slam_tests
  SOURCES jacobian_test.cpp ekf_slam_test.cpp ekf_consistency_test.cpp ring_particle_filter_test.cpp packet_likelihood_test.cpp
          innovation_monitor_test.cpp likelihood_grid_test.cpp information_window_test.cpp
          trilateration_test.cpp range_only_slam_test.cpp replay_log_test.cpp replay_meta_test.cpp odometry_bias_test.cpp
          correlated_shadowing_test.cpp ekf_shadowing_state_test.cpp replay_assumptions_test.cpp
          sensor_calibration_test.cpp range_sensor_replay_test.cpp robot_relocaliser_test.cpp heading_reset_test.cpp
  LIBS smartobj::core_slam smartobj::sim_scoring)
