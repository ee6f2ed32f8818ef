// Replacement global allocation functions, in their own file so that no caller inlines them (GCC's
// -Wmismatched-new-delete would then misread the malloc/free pair). Benchmark instrumentation only:
// the counter is the one piece of global mutable state, and no model reads it.
#include "bench/world/allocation_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
std::size_t g_allocations = 0;
}

namespace smartobj::bench {
std::size_t allocation_count() { return g_allocations; }
}  // namespace smartobj::bench

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
