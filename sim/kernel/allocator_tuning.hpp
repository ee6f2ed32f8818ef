#pragma once
// glibc's malloc serves blocks above 128 KB (every camera frame, sub-frame accumulator and image pyramid
// level) by mmap, hands them back by munmap on free, and the kernel zeroes the pages again on the next
// frame. For the camera-heavy mission that page churn was 60 % of the run's time (office: sys 15 s of a 42 s
// run; mission_small: 35 s -> 13 s wall with this tuning, byte-identical outputs). Raising the mmap and
// trim thresholds keeps those blocks in the heap for reuse. Called once at program start.
#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace smartobj::sim::kernel {

inline void tune_allocator_for_frames() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TOP_PAD, 16 * 1024 * 1024);
#endif
}

}  // namespace smartobj::sim::kernel
