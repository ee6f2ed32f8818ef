#pragma once
// Runs the seeds of a Monte Carlo batch on several threads. Each index is computed independently into the
// caller's own slot; the caller merges the slots in index order, so the output is the same whatever the
// thread count or the order the threads finish in (a run stays a pure function of its seed).
#include <functional>

namespace smartobj::bench::slam {

// Calls body(i) for every i in [0, count) on min(jobs, count) threads (jobs >= 1) and returns when all are
// done. An exception from body is caught; after every thread has joined, the one of the lowest index is
// rethrown (the same error a serial loop would have stopped at).
void run_indexed(int count, int jobs, const std::function<void(int)>& body);

// The machine's hardware threads, at least 1: the default thread count.
int default_jobs();

}  // namespace smartobj::bench::slam
