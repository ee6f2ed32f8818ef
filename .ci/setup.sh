#!/usr/bin/env bash
# One-command set-up for smartobj on Debian 12 (run as root, or with sudo available).
#   bash .ci/setup.sh run    install missing packages, build the program (Release), run scenarios/office.yaml
#   bash .ci/setup.sh test   install missing packages, build (Release), run the whole test suite (ctest)
#   bash .ci/setup.sh fuzz   build the libFuzzer targets with clang and run them for a short, fixed count
# Idempotent: packages already present are not reinstalled, and an unchanged tree rebuilds nothing.
# Environment: SMARTOBJ_WERROR=ON turns warnings into errors (CI); SMARTOBJ_BUILD_DIR (default build/release);
#              SMARTOBJ_JOBS (default: number of cores).
set -euo pipefail

mode=${1:-}
case "$mode" in
  run|test|build|fuzz) ;;
  *) echo "usage: bash .ci/setup.sh run|test|build|fuzz" >&2; exit 1 ;;
esac

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

# What the program needs to build and run scenarios/office.yaml: all that `run` installs.
packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev libopencv-dev libbox2d-dev libosmesa6-dev libyaml-cpp-dev
  libcli11-dev nlohmann-json3-dev zlib1g-dev
)
# The tests and benchmarks, the batch plots, and the photographs some scenarios wear (python3-skimage's sample
# images, public domain / CC0, credited in assets/README.md, by absolute path under
# /usr/lib/python3/dist-packages/skimage/data/): with scipy and matplotlib, most of a fresh machine's download.
[[ "$mode" != run ]] && packages+=(libgtest-dev libgmock-dev libbenchmark-dev python3 python3-matplotlib python3-skimage)
# libFuzzer is clang's; only the fuzz mode needs it.
[[ "$mode" == fuzz ]] && packages+=(clang-14 libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]})); then
  # apt's own output (a thousand lines on a fresh machine) goes to a log; one line says what happened.
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  apt_log=$(mktemp -t smartobj-apt.XXXXXX.log)
  apt_start=$SECONDS
  echo "smartobj setup: installing ${#missing[@]} packages and their dependencies (log: $apt_log) ..."
  if ! { $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
         $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$apt_log" 2>&1; then
    tail -n 20 "$apt_log" >&2
    echo "smartobj setup: installing packages failed; the whole output is in $apt_log" >&2
    exit 1
  fi
  echo "smartobj setup: installed ${missing[*]} in $((SECONDS - apt_start)) s"
fi

jobs=${SMARTOBJ_JOBS:-$(nproc)}
# Only an explicit SMARTOBJ_WERROR changes the cached setting: otherwise (b) after (a), or (a) after CI,
# would flip a compile flag and rebuild everything.
werror_flag=()
[[ -n "${SMARTOBJ_WERROR:-}" ]] && werror_flag=(-DSMARTOBJ_WERROR="$SMARTOBJ_WERROR")

if [[ "$mode" == fuzz ]]; then
  # A separate clang build holding only the fuzzers (tests/fuzz); each runs a seeded, fixed number of inputs
  # (the long runs are bench/fuzz/run.sh).
  CC=clang-14 CXX=clang++-14 cmake -S . -B build/fuzz -G Ninja -DSMARTOBJ_BUILD_BENCH=OFF >/dev/null
  cmake --build build/fuzz -j "$jobs" --target fuzzers
  ctest --test-dir build/fuzz -L fuzz --output-on-failure
  exit 0
fi

build_dir=${SMARTOBJ_BUILD_DIR:-build/release}
# `run` needs the program only; the tests and benchmarks (about half the build) are configured and built by
# `test` and `build`. Each mode sets both options, so one build folder serves them all in any order.
with_tests=ON
[[ "$mode" == run ]] && with_tests=OFF
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${werror_flag[@]}" \
      -DSMARTOBJ_BUILD_TESTS=$with_tests -DSMARTOBJ_BUILD_BENCH=$with_tests >/dev/null
targets=()
[[ "$mode" == run ]] && targets=(--target smartobj)
cmake --build "$build_dir" -j "$jobs" "${targets[@]}"

case "$mode" in
  run)
    "$build_dir/sim/cli/smartobj" run scenarios/office.yaml
    ;;
  test)
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
    ;;
esac
