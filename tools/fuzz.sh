#!/usr/bin/env bash
# Fuzzes one reader with libFuzzer (clang, ASan + UBSan), from a seed corpus of the shipped files.
#   tools/fuzz.sh TARGET SECONDS     TARGET: scenario, mesh, path_json, png, sweep_manifest, ompl_log
#   tools/fuzz.sh all SECONDS        each target in turn, SECONDS each
#   tools/fuzz.sh ci                 CI's budget: each target a fixed number of runs from seed 1
#                                    in a fresh corpus, so the same commit gives the same verdict
#   FUZZ_SEED=1 tools/fuzz.sh ...    libFuzzer's random seed (default: random)
# Builds in build/asan, the sanitizer tree tools/test.sh --sanitize shares (tools/build_trees.sh):
# the libraries are compiled once for both. The corpus grows in build/fuzz/corpus/TARGET (seeded
# on first use); a crash is written to build/fuzz/crashes/TARGET/ and the script exits non-zero:
# make it a file under tests/data/fuzz_regressions/TARGET/ (replayed by the test suite) and fix it.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/build_trees.sh
targets=(scenario mesh path_json png sweep_manifest ompl_log)
target=${1:?usage: tools/fuzz.sh TARGET SECONDS (TARGET: scenario, mesh, path_json, png, sweep_manifest, ompl_log, all, ci)}
case "$target" in
  ci) ;;
  all|scenario|mesh|path_json|png|sweep_manifest|ompl_log) seconds=${2:?usage: tools/fuzz.sh TARGET SECONDS} ;;
  *) echo "unknown target $target" >&2; exit 2 ;;
esac
# One build of every target (they share the libraries) before the runs, which then build nothing.
if [ -z "${DEFVOL_FUZZ_BUILT:-}" ]; then
  configure_tree asan
  if [ "$target" = ci ] || [ "$target" = all ]; then
    cmake --build build/asan -j"$build_jobs" --target "${targets[@]/#/fuzz_}"
  else
    cmake --build build/asan -j"$build_jobs" --target "fuzz_$target"
  fi
  export DEFVOL_FUZZ_BUILT=1
fi
if [ "$target" = ci ]; then
  rm -rf build/fuzz/ci_corpus
  # About a minute each here (mesh runs are slow: assimp sets up every importer per file).
  for run in scenario:60000 mesh:2000 path_json:100000 png:50000 sweep_manifest:30000 \
    ompl_log:100000; do
    FUZZ_SEED=1 FUZZ_RUNS=${run#*:} FUZZ_CORPUS=build/fuzz/ci_corpus "$0" "${run%%:*}" 0
  done
  exit 0
fi
if [ "$target" = all ]; then
  for t in "${targets[@]}"; do "$0" "$t" "$seconds"; done
  exit 0
fi

corpus=${FUZZ_CORPUS:-build/fuzz/corpus}/$target
crashes=build/fuzz/crashes/$target
mkdir -p "$corpus" "$crashes"
seed() {  # copies the shipped files of these kinds into the corpus (once)
  find "$@" -type f 2>/dev/null | while read -r f; do cp -n "$f" "$corpus/" 2>/dev/null || true; done
}
if [ -z "$(ls -A "$corpus")" ]; then
  case "$target" in
    scenario) seed scenarios tests/data/bad_scenarios tests/data/scenarios -name '*.yaml' ;;
    mesh) # the format byte first: 0 stl, 1 obj, 2 dae, 3 ply
      i=0
      for f in $(find assets tests/data -type f \( -name '*.stl' -o -name '*.obj' -o -name '*.dae' -o -name '*.ply' \) -size -2M); do
        case "$f" in *.stl) b='\x00';; *.obj) b='\x01';; *.dae) b='\x02';; *.ply) b='\x03';; esac
        { printf "$b"; cat "$f"; } > "$corpus/seed_$i"; i=$((i + 1))
      done ;;
    path_json) seed tests/data/fuzz_seeds/path_json -name '*.json' ;;
    png) seed tests/data -name '*.png' ;;
    sweep_manifest) seed scenarios/sweeps tests/data/bad_sweeps -name '*.yaml' ;;
    ompl_log) seed tests/data/fuzz_seeds/ompl_log -name '*.log' ;;
  esac
fi
regressions=tests/data/fuzz_regressions/$target
[ -d "$regressions" ] && cp -n "$regressions"/* "$corpus/" 2>/dev/null || true

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan_suppressions.txt"
budget=(-max_total_time="$seconds")
[ -n "${FUZZ_RUNS:-}" ] && budget=(-runs="$FUZZ_RUNS")
echo "fuzzing $target: ${budget[*]} (corpus $corpus, $(ls "$corpus" | wc -l) files)"
build/asan/bin/fuzz_"$target" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 -seed="${FUZZ_SEED:-0}" -artifact_prefix="$crashes/" \
  "$corpus"
