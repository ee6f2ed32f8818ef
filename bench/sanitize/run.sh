#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (gcc, -O1 with NDEBUG as in Release, its own build folder):
# any report stops the test that hit it (halt_on_error), so a clean pass means no sanitizer finding in any test.
# The descriptor clouds are seeded from the Release build's cache when it has one (clouds are keyed by their
# inputs, not by the build); the clouds the tests build themselves are still built under the sanitizers.
#   bench/sanitize/run.sh [ctest options...]      e.g. -R Scenario to run a subset
# Knobs: BUILD (build/asan), JOBS (2), CACHE_FROM (build/release/descriptor-cache), TARGETS (default: everything;
# e.g. "smartobj sim_scenario_tests" builds and so runs only those test programs), BENCH (OFF; ON builds the
# benchmarks too, whose test program bench_slam_tests is then part of the suite). Writes BUILD/ctest.log and
# prints ctest's summary.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${BUILD:-build/asan}
jobs=${JOBS:-2}
cache_from=${CACHE_FROM:-build/release/descriptor-cache}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DSMARTOBJ_BUILD_BENCH="${BENCH:-OFF}" -DSMARTOBJ_WERROR=OFF >/dev/null
read -r -a targets <<< "${TARGETS:-all}"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
if [[ -d "$cache_from" && ! -d "$build/descriptor-cache" ]]; then cp -r "$cache_from" "$build/descriptor-cache"; fi
# detect_leaks: a leak is a finding too. The program's own child processes (mc workers, the CLI tests) inherit these.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0
# Leaks inside third-party libraries (libOSMesa's context state) are suppressed by name, nothing of smartobj.
export LSAN_OPTIONS="suppressions=$PWD/bench/sanitize/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
start=$SECONDS
set +e
# package_consumer is left out: it builds a separate project against the installed libraries without the
# sanitizer flags, which cannot link against sanitized objects (a packaging check, run by the Release suite).
ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 3600 -E '^package_consumer$' "$@" > "$build/ctest.log" 2>&1
code=$?
set -e
grep -E "tests passed|tests failed|Total Test time" "$build/ctest.log" || true
grep -E "ERROR: AddressSanitizer|runtime error:|LeakSanitizer" "$build/ctest.log" | sort | uniq -c | head -20 || true
echo "sanitize: ctest exit $code in $((SECONDS - start)) s (log: $build/ctest.log)" >&2
exit $code
