#!/usr/bin/env bash
# Times one sweep two ways on this machine, one after the other: through a private one-node Slurm
# (tests/slurm/one_node_cluster.sh; as root) and through `defvol sweep run --jobs N`, then prints
# both merged tables, both wall times and whether every path.json is the same bytes.
#   tools/bench_slurm_sweep.sh [MANIFEST] [JOBS] [TASKS_PER_JOB]
#   (default scenarios/sweeps/posts.yaml, 2 at a time, 1 sweep task per array task)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
manifest=$(realpath "${1:-$root/scenarios/sweeps/posts.yaml}")
jobs=${2:-2}
per_job=${3:-1}
defvol="$root/build/release/bin/defvol"
[ -x "$defvol" ] || { echo "bench_slurm_sweep: build first (tools/test.sh)" >&2; exit 2; }
# shellcheck source-path=SCRIPTDIR/../tests/slurm
# shellcheck source=one_node_cluster.sh
source "$root/tests/slurm/one_node_cluster.sh"
slurm_require_or_skip

work=$(mktemp -d /tmp/defvol_bench_slurm.XXXXXX)
chmod 755 "$work"  # munged (the munge user) must reach its socket folder inside
trap 'slurm_cluster_stop || true; rm -rf "$work"' EXIT
mkdir -p "$work/cluster"
slurm_cluster_start "$work/cluster"

start=$(date +%s%N)
"$defvol" sweep slurm "$manifest" --out "$work/slurm" --max-parallel "$jobs" \
  --tasks-per-job "$per_job" > "$work/submit.txt"
array=$(sed -n 's/^submitted array job \([0-9]*\).*/\1/p' "$work/submit.txt")
merge=$(sed -n 's/^submitted merge job \([0-9]*\).*/\1/p' "$work/submit.txt")
slurm_wait_jobs 3600 "$array" "$merge"
slurm_ms=$((($(date +%s%N) - start) / 1000000))

start=$(date +%s%N)
"$defvol" sweep run "$manifest" --out "$work/local" --jobs "$jobs" > "$work/local.txt"
local_ms=$((($(date +%s%N) - start) / 1000000))

echo "== through Slurm (one node, $(nproc) CPUs, array %$jobs, $per_job task(s) per array task): submit to merged, $((slurm_ms / 1000)).$((slurm_ms % 1000 / 100)) s"
sed -n '/^scenario /,/tasks complete\|have no result/p' "$work/slurm/logs/merge-$merge.out"
echo "== sweep run --jobs $jobs: $((local_ms / 1000)).$((local_ms % 1000 / 100)) s"
sed -n '/^scenario /,/tasks complete\|have no result/p' "$work/local.txt"
same=0 differ=0
for task in "$work"/local/tasks/*/; do
  i=$(basename "$task")
  [ -f "$task/path.json" ] || continue
  if cmp -s "$task/path.json" "$work/slurm/tasks/$i/path.json"; then
    same=$((same + 1))
  else
    differ=$((differ + 1))
  fi
done
echo "== path.json: $same the same bytes, $differ different"
