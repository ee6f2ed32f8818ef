# Monte Carlo batches: variants, resumable runs in worker processes, shards, merge, summary, plots.
# sim_batch needs no simulator (summaries and merges of existing runs); sim_batch_run is the worker's run.
smartobj_module(sim_batch
  SOURCES stats.cpp mean_interval.cpp variant.cpp load_variant.cpp layout.cpp process_pool.cpp collect.cpp summary.cpp
          progress.cpp merge.cpp plots.cpp python_interpreter.cpp plan.cpp report.cpp runs_table.cpp
  PUBLIC_LIBS smartobj::sim_scenario nlohmann_json::nlohmann_json
  PRIVATE_LIBS yaml-cpp)
smartobj_module(sim_batch_run
  SOURCES run_single.cpp
  PUBLIC_LIBS smartobj::sim_batch smartobj::sim_cosim)
