# The batch examples of bench/batch, run as a user would from the project root.
set(batch_env "SMARTOBJ_CACHE_DIR=${PROJECT_BINARY_DIR}/descriptor-cache")

add_test(NAME bench_batch_analyse_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analyse_runs_test.sh $<TARGET_FILE:smartobj>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(bench_batch_analyse_runs PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${batch_env}"
                     FIXTURES_REQUIRED descriptor_cache TIMEOUT 300)

# A real single-node Slurm (about 30 s): skipped (77) where slurmctld or root is missing, as on CI. It uses
# both cores and fixed TCP ports, so it runs alone.
add_test(NAME bench_batch_slurm_check
         COMMAND bash ${PROJECT_SOURCE_DIR}/bench/batch/slurm_check.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(bench_batch_slurm_check PROPERTIES SKIP_RETURN_CODE 77 LABELS slurm RUN_SERIAL TRUE
                     ENVIRONMENT "${batch_env};SMARTOBJ=$<TARGET_FILE:smartobj>"
                     FIXTURES_REQUIRED descriptor_cache TIMEOUT 900)
