#pragma once
// Instrumentation for benchmarks: the number of global operator new calls so far. Linking
// allocation_counter.cpp replaces the global operator new/delete of the program.
#include <cstddef>

namespace smartobj::bench {
std::size_t allocation_count();
}
