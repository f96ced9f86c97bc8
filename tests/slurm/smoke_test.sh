#!/usr/bin/env bash
# Proves the private one-node Slurm cluster works here: a throttled job array
# plus an afterok dependent job run and produce their output, and a dependent
# job whose array loses a task is removed (--kill-on-invalid-dep) instead of
# pending forever. Exit 0 on success, 77 if this host can't run Slurm.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source-path=SCRIPTDIR source=one_node_cluster.sh
source "${here}/one_node_cluster.sh"

slurm_require_or_skip

dir=$(mktemp -d "${TMPDIR:-/tmp}/slurm-smoke.XXXXXX")
cleanup() {
  slurm_cluster_stop
  if [[ -n ${SLURM_SMOKE_KEEP:-} ]]; then echo "kept ${dir}" >&2; else rm -rf "${dir}"; fi
}
trap cleanup EXIT
# Make Ctrl-C / kill run the EXIT trap with the conventional status.
trap 'exit 130' INT
trap 'exit 143' TERM HUP

# Microseconds since the epoch (the separator in EPOCHREALTIME follows the locale).
now_us() { echo "${EPOCHREALTIME//[.,]/}"; }
t0=$(now_us)
stamp() {
  local us=$(($(now_us) - t0))
  printf '[%3d.%02ds] %s\n' $((us / 1000000)) $((us % 1000000 / 10000)) "$*"
}
fail() { echo "FAIL: $*" >&2; exit 1; }

slurm_cluster_start "${dir}"
stamp "cluster up (SLURM_CONF=${SLURM_CONF})"

# --- 1. array + afterok dependent: everything runs and writes its output.
# The body is single-quoted on purpose: the job expands it, not this script.
# shellcheck disable=SC2016
array=$(sbatch --parsable --array=0-2%2 --output="${dir}/out-%A_%a.txt" \
  --wrap 'echo task $SLURM_ARRAY_TASK_ID')
merge=$(sbatch --parsable --dependency="afterok:${array}" --kill-on-invalid-dep=yes \
  --output="${dir}/merged-%j.txt" --wrap 'echo merged')
stamp "submitted array ${array} and dependent ${merge}"
slurm_wait_jobs 60 "${array}" "${merge}"
stamp "array and dependent finished"

for i in 0 1 2; do
  f=${dir}/out-${array}_${i}.txt
  [[ -f ${f} ]] || fail "missing ${f}"
  [[ $(<"${f}") == "task ${i}" ]] || fail "${f} says '$(<"${f}")', expected 'task ${i}'"
done
f=${dir}/merged-${merge}.txt
[[ -f ${f} ]] || fail "missing ${f} (dependent job never ran?)"
[[ $(<"${f}") == merged ]] || fail "${f} says '$(<"${f}")', expected 'merged'"
stamp "all four output files correct"

# --- 2. cancel one array task: the afterok dependent can never run and must be
# removed rather than left pending.
sleeper=$(sbatch --parsable --array=0-2%2 --output=/dev/null --wrap 'sleep 30')
doomed=$(sbatch --parsable --dependency="afterok:${sleeper}" --kill-on-invalid-dep=yes \
  --output=/dev/null --wrap 'echo should never run')
stamp "submitted sleeping array ${sleeper} and dependent ${doomed}"
# Cancel a task that is actually running, so this exercises signalling a live
# array task, not just dropping a pending record.
deadline=$((SECONDS + 30))
until [[ $(squeue -h -j "${sleeper}_1" -o %T 2>/dev/null) == RUNNING ]]; do
  ((SECONDS < deadline)) || fail "task ${sleeper}_1 never started"
  sleep 0.25
done
scancel "${sleeper}_1"
stamp "cancelled ${sleeper}_1"
slurm_wait_jobs 20 "${sleeper}_1"
# Slurm 22.05 only fails an afterok on an array once every task has ended, so
# the dependent stays pending until the other sleeps finish (~30 s).
stamp "${sleeper}_1 gone from the queue; dependent is $(squeue -h -j "${doomed}" -o '%T (%r)' 2>/dev/null)"
slurm_wait_jobs 90 "${doomed}"
stamp "dependent ${doomed} gone from the queue"

doomed_info=$(scontrol show job "${doomed}")
grep -q 'JobState=CANCELLED' <<<"${doomed_info}" ||
  fail "dependent ${doomed} left the queue but was not cancelled: ${doomed_info}"
grep -q 'Reason=DependencyNeverSatisfied' <<<"${doomed_info}" ||
  fail "dependent ${doomed} was cancelled for the wrong reason: ${doomed_info}"
task1_state=$(scontrol show job "${sleeper}_1" | grep -o 'JobState=[A-Z]*')
[[ ${task1_state} == JobState=CANCELLED ]] || fail "${sleeper}_1 ended as ${task1_state}"
stamp "dependent cancelled (DependencyNeverSatisfied); ${sleeper}_1 ${task1_state}"

slurm_cluster_stop
stamp "cluster stopped"
echo "PASS"
