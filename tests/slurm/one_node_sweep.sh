#!/usr/bin/env bash
# A sweep through a real Slurm (ctest -L slurm; tools/test.sh --slurm): starts a private one-node
# cluster (one_node_cluster.sh), submits 2 scenarios x 3 seeds with `defvol sweep slurm`, waits for
# the array and its merge job, checks the merged logs, compares every path with `defvol sweep run`
# on the same manifest byte for byte, then cancels one running array task, checks that the merge
# lists it missing, resubmits, and checks that only it ran again. The daemons it started are
# stopped whatever happens (trap).
#   one_node_sweep.sh DEFVOL SCENARIO_DIR TEST_DATA_DIR
set -euo pipefail

defvol=$1
scenarios=$2
test_data=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source-path=SCRIPTDIR
# shellcheck source=one_node_cluster.sh
source "$here/one_node_cluster.sh"

fail() {
  echo "one_node_sweep: FAIL: $*" >&2
  exit 1
}

# CI sets DEFVOL_REQUIRE_SLURM=1: there a missing Slurm is a failure, not a skip.
if [ "${DEFVOL_REQUIRE_SLURM:-0}" = 1 ]; then
  (slurm_require_or_skip) || fail "Slurm cannot run here (above); tools/install-deps.sh installs it"
else
  slurm_require_or_skip
fi

work=$(mktemp -d /tmp/defvol_slurm_sweep.XXXXXX)
chmod 755 "$work"  # munged (the munge user) must reach its socket folder inside
cleanup() {
  slurm_cluster_stop || true
  rm -rf "$work"
}
trap cleanup EXIT

started=$SECONDS
mkdir -p "$work/cluster"
slurm_cluster_start "$work/cluster"
echo "one_node_sweep: cluster up in $((SECONDS - started)) s"

# The job ids `sweep slurm` printed: "submitted array job N (...)", "submitted merge job M ...".
array_job() { sed -n 's/^submitted array job \([0-9]*\).*/\1/p' "$1" | tail -n 1; }
merge_job() { sed -n 's/^submitted merge job \([0-9]*\).*/\1/p' "$1" | tail -n 1; }

# ---- 2 scenarios x 3 seeds through Slurm, and the same through sweep run ------------------------
cat > "$work/pair.yaml" <<EOF
name: pair
scenarios: [$scenarios/small_post.yaml, $scenarios/cable_frame.yaml]
seeds: {count: 3}
time_limit: 60
EOF
# Two sweep tasks per array task: the chunked script, on a real Slurm.
"$defvol" sweep slurm "$work/pair.yaml" --out "$work/via_slurm" --max-parallel 2 --tasks-per-job 2 \
  | tee "$work/submit.txt"
grep -q "(--array=0-2%2)" "$work/submit.txt" || fail "6 tasks, 2 per array task: not 3 array tasks"
array=$(array_job "$work/submit.txt")
merge=$(merge_job "$work/submit.txt")
if [ -z "$array" ] || [ -z "$merge" ]; then fail "no job ids in the submission's output"; fi
t0=$SECONDS
slurm_wait_jobs 300 "$array" "$merge"
echo "one_node_sweep: array $array and merge $merge done in $((SECONDS - t0)) s"

merge_out="$work/via_slurm/logs/merge-$merge.out"
[ -f "$merge_out" ] || fail "the merge job wrote no $merge_out (did it run?)"
grep -q "all 6 tasks complete" "$merge_out" || { cat "$merge_out"; fail "merge: not all complete"; }
cat "$merge_out"

# The merged logs' structure: OMPL's header, one planner of the setting, its three runs.
for name in small_post cable_frame; do
  log="$work/via_slurm/merged/$name.log"
  [ -f "$log" ] || fail "no $log"
  head -n 2 "$log" | grep -q "^Experiment defvol_$name$" || fail "$log: experiment"
  grep -q "^1 planners$" "$log" || fail "$log: planner count"
  grep -q "^geometric_QuasiStaticPRM_default$" "$log" || fail "$log: planner name"
  grep -q "^3 runs$" "$log" || fail "$log: run count"
  runs=$(grep -c '; $' "$log")
  [ "$runs" -eq 3 ] || fail "$log: $runs run lines, expected 3"
  [ "$(tail -n 1 "$log")" = "." ] || fail "$log: does not end with '.'"
done

"$defvol" sweep run "$work/pair.yaml" --out "$work/local" --jobs 2 > "$work/local.txt"
for i in 0 1 2 3 4 5; do
  a="$work/via_slurm/tasks/$i/path.json"
  b="$work/local/tasks/$i/path.json"
  if [ ! -f "$a" ] || [ ! -f "$b" ]; then fail "task $i: a path.json is missing"; fi
  cmp -s "$a" "$b" || fail "task $i: Slurm's path.json differs from sweep run's"
done
echo "one_node_sweep: the 6 paths of Slurm and of sweep run --jobs 2 are the same bytes"

# ---- scancel one running task, see it missing, resubmit ------------------------------------------
# Tasks 3-5 plan a sealed goal until their 8 s limit (a result: no path), long enough to cancel.
cat > "$work/resume.yaml" <<EOF
name: resume
scenarios: [$scenarios/small_post.yaml, $test_data/scenarios/sealed_goal.yaml]
seeds: {count: 3}
time_limit: 8
EOF
"$defvol" sweep slurm "$work/resume.yaml" --out "$work/resume" --max-parallel 2 \
  | tee "$work/submit2.txt"
array=$(array_job "$work/submit2.txt")
merge=$(merge_job "$work/submit2.txt")
state=""
for _ in $(seq 1 600); do
  state=$(squeue -h -j "${array}_4" -o %T 2>/dev/null || true)
  [ "$state" = "RUNNING" ] && break
  sleep 0.1
done
[ "$state" = "RUNNING" ] || fail "task 4 never ran (state '$state')"
sleep 2  # inside its planning
scancel "${array}_4"
slurm_wait_jobs 300 "$array" "$merge"
if "$defvol" sweep merge "$work/resume" > "$work/merge2.txt"; then
  fail "merge after the scancel says complete"
fi
grep -q "1 of 6 tasks have no result: 4$" "$work/merge2.txt" \
  || { cat "$work/merge2.txt"; fail "the cancelled task is not listed as missing"; }
[ ! -e "$work/resume/tasks/4" ] || fail "the cancelled task left a result"
[ ! -e "$work/resume/logs/merge-$merge.out" ] \
  || fail "the merge job ran although a task was cancelled (afterok)"
echo "one_node_sweep: task 4 cancelled; merge lists it; the merge job was not run"

stamps() { for i in 0 1 2 3 5; do stat -c '%i %Y' "$work/resume/tasks/$i/task.json"; done; }
before=$(stamps)
"$defvol" sweep slurm "$work/resume.yaml" --out "$work/resume" --max-parallel 2 \
  | tee "$work/submit3.txt"
grep -q "(--array=4%2)" "$work/submit3.txt" || fail "the resubmission is not task 4 alone"
array=$(array_job "$work/submit3.txt")
merge=$(merge_job "$work/submit3.txt")
slurm_wait_jobs 300 "$array" "$merge"
grep -q "all 6 tasks complete" "$work/resume/logs/merge-$merge.out" \
  || { cat "$work/resume/logs/merge-$merge.out"; fail "the resubmission did not complete it"; }
[ "$(stamps)" = "$before" ] || fail "the resubmission re-ran tasks that were complete"
echo "one_node_sweep: resubmitted task 4 alone; all 6 complete; nothing else re-ran"
echo "one_node_sweep: PASS in $((SECONDS - started)) s"
