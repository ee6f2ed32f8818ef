smartobj_test(sim_cosim_tests SOURCES co_simulation_test.cpp descriptor_store_test.cpp descriptor_cache_test.cpp map_animation_test.cpp
                              mission_frames_test.cpp mission_run_test.cpp object_scoring_test.cpp cloud_progress_test.cpp cloud_prefetch_test.cpp
                              range_sensor_run_test.cpp
              LIBS smartobj::sim_cosim)
