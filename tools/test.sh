#!/usr/bin/env bash
# Builds defvol and runs its tests through ctest (the build trees: tools/build_trees.sh).
#   tools/test.sh             Release build in build/release, every test but the Slurm one (the
#                             install tests, ctest -L install, install the whole build into
#                             build/release/tests/install_test, so the build comes first)
#   tools/test.sh --sanitize  unit, planning and render tests under AddressSanitizer + UBSan, in
#                             build/asan, the tree the fuzz targets are built in too (Mesa's own
#                             small leaks suppressed: lsan_suppressions.txt)
#   tools/test.sh --tsan      the tests that plan or encode PNGs on several threads, under
#                             ThreadSanitizer, in build/tsan
#   tools/test.sh --slurm     the sweep through a real one-node Slurm (ctest -L slurm, as root: it
#                             starts munged, slurmctld and slurmd of its own and stops them), on the
#                             Release build (brought up to date first: after the default run, a
#                             no-op)
# Each run ends with its ten slowest tests. No test may take more than 15 minutes (ctest
# --timeout; the Slurm test sets its own).
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/build_trees.sh

# ctest on a tree, its output kept beside it for the slowest-tests report.
run_ctest() {
  local tree=$1
  shift
  local log="build/$tree/ctest_output.txt"
  local rc=0
  ctest --test-dir "build/$tree" --output-on-failure --timeout 900 "$@" 2>&1 | tee "$log" ||
    rc=$?
  slowest_tests "$log"
  return "$rc"
}

case "${1:-}" in
  --sanitize)
    configure_tree asan
    cmake --build build/asan -j"$build_jobs" --target defvol_unit_tests defvol_planning_tests \
      defvol_render_tests
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    export LSAN_OPTIONS="suppressions=$PWD/tools/lsan_suppressions.txt"
    run_ctest asan -j"$build_jobs" -L "unit|planning|render"
    ;;
  --tsan)
    configure_tree tsan
    cmake --build build/tsan -j"$build_jobs" --target defvol_planning_tests defvol_render_tests
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
    run_ctest tsan -j"$build_jobs" -L "planning|render" \
      -R "PlannerThreads|OrderedSpeculationThreads|OrderedPngWriter"
    ;;
  --slurm)
    # After the default run (as in CI) the tree is up to date and this builds nothing.
    [ -f build/release/CMakeCache.txt ] || configure_tree release
    cmake --build build/release -j"$build_jobs"
    run_ctest release -L slurm
    ;;
  "")
    configure_tree release
    cmake --build build/release -j"$build_jobs"
    run_ctest release -j"$build_jobs" -LE slurm
    ;;
  *)
    echo "usage: tools/test.sh [--sanitize | --tsan | --slurm]" >&2
    exit 2
    ;;
esac
