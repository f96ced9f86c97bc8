#!/usr/bin/env bash
# Builds defvol (Release) and runs the whole test suite through ctest.
#   tools/test.sh             Release build in build/release, every test (the install tests,
#                             ctest -L install, install the whole build into
#                             build/release/tests/install_test, so the build comes first)
#   tools/test.sh --sanitize  unit, planning and render tests built with AddressSanitizer + UBSan,
#                             in build/asan (Mesa's own small leaks suppressed: lsan_suppressions.txt)
#   tools/test.sh --tsan      the tests that plan or encode PNGs on several threads, built with ThreadSanitizer
#                             in build/tsan
#   tools/test.sh --slurm     the sweep through a real one-node Slurm (ctest -L slurm, as root: it
#                             starts munged, slurmctld and slurmd of its own and stops them), on the
#                             Release build; the default run leaves it out
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

if [ "${1:-}" = "--sanitize" ]; then
  cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEFVOL_SANITIZE=ON \
    -DDEFVOL_BUILD_BENCHMARKS=OFF
  cmake --build build/asan -j"$jobs" --target defvol_unit_tests defvol_planning_tests \
    defvol_render_tests
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS="suppressions=$PWD/tools/lsan_suppressions.txt"
  ctest --test-dir build/asan --output-on-failure -j"$jobs" -L "unit|planning|render"
elif [ "${1:-}" = "--tsan" ]; then
  cmake -S . -B build/tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEFVOL_SANITIZE_THREAD=ON \
    -DDEFVOL_BUILD_BENCHMARKS=OFF
  cmake --build build/tsan -j"$jobs" --target defvol_planning_tests defvol_render_tests
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  ctest --test-dir build/tsan --output-on-failure -j1 -L "planning|render" \
    -R "PlannerThreads|OrderedSpeculationThreads|OrderedPngWriter"
elif [ "${1:-}" = "--slurm" ]; then
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
  cmake --build build/release -j"$jobs"
  ctest --test-dir build/release --output-on-failure -L slurm
else
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release
  cmake --build build/release -j"$jobs"
  ctest --test-dir build/release --output-on-failure -j"$jobs" -LE slurm
fi
