// Linked into every test program: points the test, and the smartobj processes it starts, at the build
// folder's shared descriptor cache (filled once by the descriptor_cache_warmup fixture), unless the caller
// chose another. ctest's ENVIRONMENT property cannot carry a second variable through gtest_discover_tests
// (the list separator splits it), hence this.
#include <cstdlib>
#include <string>

#include "sim/kernel/allocator_tuning.hpp"

namespace {

const bool kCacheDirSet = [] {
  smartobj::sim::kernel::tune_allocator_for_frames();  // the tests render frames too
  if (const char* build = std::getenv("SMARTOBJ_BUILD_DIR"); build && *build)
    ::setenv("SMARTOBJ_CACHE_DIR", (std::string(build) + "/descriptor-cache").c_str(), 0);
  return true;
}();

}  // namespace
