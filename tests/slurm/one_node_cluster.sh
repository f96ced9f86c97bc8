# shellcheck shell=bash
# A private one-node Slurm cluster for tests. Source this file, then:
#
#   slurm_require_or_skip                 # exit 77 (ctest skip) if we can't run
#   dir=$(mktemp -d)
#   trap 'slurm_cluster_stop; rm -rf "$dir"' EXIT
#   slurm_cluster_start "$dir"            # exports SLURM_CONF for the clients
#   id=$(sbatch --parsable --wrap true)
#   slurm_wait_jobs 60 "$id"
#
# Design notes (the why):
# - Everything (config, state, spool, logs, pid files, munge socket) lives under
#   DIR, and the ports are non-default and probed free, so a system Slurm or
#   munge on the same host is neither used nor disturbed, and parallel test
#   runs don't share state.
# - munged runs privately too (own socket under DIR, AuthInfo=socket=...): the
#   system /run/munge may not exist in a container, and using it would mean
#   deciding whether to start/stop a system daemon. It reuses the packaged key
#   (/etc/munge/munge.key) when there is one; otherwise it gets a throwaway key
#   under DIR rather than writing into /etc.
# - All three daemons run in the foreground (-D / --foreground) as background
#   children of the calling shell: their pids are known exactly ($!), they can
#   be reaped with `wait`, and a test runner that kills the whole process tree
#   on timeout (ctest does) gets them too. A self-daemonising munged would be
#   reparented to init and escape that.
# - Each daemon gets its own session (setsid) so that a terminal's Ctrl-C
#   reaches only the test script, whose trap then stops things in order.
# - Stopping cancels all jobs first (slurmd deliberately leaves running jobs
#   alive when it exits), then stops slurmd, slurmctld, munged, and finally
#   KILLs any slurmstepd/job process of this cluster that is somehow left.
# - A small watchdog does the same if the calling shell dies without running
#   its EXIT trap (SIGKILL).
# - Works under `set -euo pipefail` in the caller: every command that may
#   legitimately fail is guarded.

# Pids this library started; slurm_cluster_stop kills exactly these.
_SLURM_TEST_MUNGED_PID=""
_SLURM_TEST_SLURMCTLD_PID=""
_SLURM_TEST_SLURMD_PID=""
_SLURM_TEST_WATCHDOG_PID=""
_SLURM_TEST_DIR=""

# Exit 77 (ctest's SKIP_RETURN_CODE) with a reason if this host can't run the
# cluster. slurmd must be root to launch jobs as their owner, and slurm.conf
# here says SlurmUser=root.
slurm_require_or_skip() {
  local cmd
  if [[ ${EUID} -ne 0 ]]; then
    echo "SKIP: the private Slurm cluster needs root (slurmd launches jobs as their owner)" >&2
    exit 77
  fi
  for cmd in slurmctld slurmd munged munge unmunge sbatch squeue scontrol scancel sinfo setpriv setsid ss; do
    if ! command -v "${cmd}" >/dev/null 2>&1 && [[ ! -x /usr/sbin/${cmd} ]]; then
      echo "SKIP: '${cmd}' is not installed (tools/install-deps.sh installs slurm-wlm and munge)" >&2
      exit 77
    fi
  done
  if ! id munge >/dev/null 2>&1; then
    echo "SKIP: there is no 'munge' user to run munged as (is the munge package installed?)" >&2
    exit 77
  fi
}

# The daemons live in /usr/sbin, which isn't always on a test runner's PATH.
_slurm_test_bin() {
  if command -v "$1" >/dev/null 2>&1; then command -v "$1"; else echo "/usr/sbin/$1"; fi
}

# Prints "CTLD_PORT SLURMD_PORT": a consecutive pair nobody listens on. The
# start is randomised so that concurrent test runs rarely probe the same pair
# (the probe and the bind can't be atomic).
_slurm_test_free_ports() {
  local base=$((16817 + 2 * (RANDOM % 500))) i p
  for ((i = 0; i < 200; i++, base += 2)); do
    p=$((base + 1))
    if [[ -z $(ss -Htan "( sport = :${base} or sport = :${p} )" 2>/dev/null) ]]; then
      echo "${base} ${p}"
      return 0
    fi
  done
  echo "one_node_cluster: no free port pair found above 16817" >&2
  return 1
}

_slurm_test_dump_logs() {
  local f
  for f in "${_SLURM_TEST_DIR}"/*.out "${_SLURM_TEST_DIR}"/*.log; do
    [[ -s ${f} ]] || continue
    echo "----- ${f} (last 40 lines) -----" >&2
    tail -n 40 "${f}" >&2 || true
  done
}

# slurm_cluster_start DIR: start munged, slurmctld and slurmd on this host,
# configured entirely under DIR (a fresh directory), and export SLURM_CONF so
# sbatch/squeue/scontrol/scancel talk to it. Returns when the node is idle.
slurm_cluster_start() {
  local dir=${1:?usage: slurm_cluster_start DIR}
  local node ports ctld_port slurmd_port cpus mem_mb key deadline state
  dir=$(cd "${dir}" && pwd -P)
  _SLURM_TEST_DIR=${dir}

  # munged refuses a socket unless every directory on its path is executable
  # by all (clients of any uid must reach it) and not writable by others;
  # mktemp -d gives 0700.
  chmod 755 "${dir}"
  mkdir -p "${dir}/munge" "${dir}/state" "${dir}/spool"
  chown munge:munge "${dir}/munge"
  chmod 755 "${dir}/munge"

  key=/etc/munge/munge.key
  if [[ ! -s ${key} ]]; then
    key=${dir}/munge/munge.key
    if command -v mungekey >/dev/null 2>&1 || [[ -x /usr/sbin/mungekey ]]; then
      setpriv --reuid=munge --regid=munge --clear-groups -- \
        "$(_slurm_test_bin mungekey)" --create --keyfile="${key}"
    else
      # munge < 0.5.14 has no mungekey; any 1024 random bytes make a key.
      dd if=/dev/urandom of="${key}" bs=1 count=1024 status=none
      chown munge:munge "${key}"
      chmod 600 "${key}"
    fi
  fi

  # setpriv, not runuser/su: it execs in place (runuser forks and waits), so $!
  # is munged itself, which we can signal and reap. Likewise this must not go
  # through a shell function, whose backgrounded subshell would own the pid.
  # setsid (which also execs in place here: a background job of a shell
  # without job control is no group leader) keeps a terminal's Ctrl-C, sent to
  # the whole foreground process group, away from the daemons: they handle
  # SIGINT as "shut down now", which would race our orderly stop.
  # In the foreground munged logs to stderr (munged.out), not to --log-file.
  setsid setpriv --reuid=munge --regid=munge --clear-groups -- \
    "$(_slurm_test_bin munged)" --foreground \
    --socket="${dir}/munge/munge.socket" --key-file="${key}" \
    --pid-file="${dir}/munge/munged.pid" --seed-file="${dir}/munge/munged.seed" \
    </dev/null >"${dir}/munged.out" 2>&1 &
  _SLURM_TEST_MUNGED_PID=$!
  deadline=$((SECONDS + 10))
  until munge -n -S "${dir}/munge/munge.socket" 2>/dev/null | unmunge -S "${dir}/munge/munge.socket" >/dev/null 2>&1; do
    if ! _slurm_test_alive "${_SLURM_TEST_MUNGED_PID}" || ((SECONDS >= deadline)); then
      echo "one_node_cluster: munged did not come up" >&2
      _slurm_test_dump_logs
      slurm_cluster_stop
      return 1
    fi
    sleep 0.2
  done

  # slurmd identifies its NodeName by the short hostname.
  node=$(hostname -s)
  ports=$(_slurm_test_free_ports) || { slurm_cluster_stop; return 1; }
  read -r ctld_port slurmd_port <<<"${ports}"
  cpus=$(nproc)
  # Half the RAM, at most 1 GiB: slurmd drains a node whose configured memory
  # exceeds what it finds, and tests don't need more.
  mem_mb=$(awk '/^MemTotal:/ { m = int($2 / 2048); print (m > 1024 ? 1024 : (m < 1 ? 1 : m)) }' /proc/meminfo)

  cat >"${dir}/slurm.conf" <<EOF
# Generated by tests/slurm/one_node_cluster.sh; lives and dies with this dir.
ClusterName=defvoltest
SlurmctldHost=${node}(127.0.0.1)
SlurmctldPort=${ctld_port}
SlurmdPort=${slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
# Used by both auth/munge and cred/munge (slurm.conf(5), 22.05).
AuthInfo=socket=${dir}/munge/munge.socket
StateSaveLocation=${dir}/state
SlurmdSpoolDir=${dir}/spool
SlurmctldPidFile=${dir}/slurmctld.pid
SlurmdPidFile=${dir}/slurmd.pid
SlurmctldLogFile=${dir}/slurmctld.log
SlurmdLogFile=${dir}/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MpiDefault=none
# No cgroups: containers rarely delegate them, and tests don't need limits.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
# Tests submit a handful of jobs and wait on them: schedule on every event
# instead of batching submissions for 3 s (batch_sched_delay default).
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmdTimeout=30
# Short enough that cancelled jobs die fast (default 30 s between TERM and KILL).
KillWait=2
# Finished jobs stay visible to 'scontrol show job' for a minute so tests can
# check how they ended; waiting uses squeue, which hides them at once anyway.
MinJobAge=60
MaxArraySize=${SLURM_TEST_MAX_ARRAY_SIZE:-1001}
# The node is whatever this file says, not what slurmd probes, so a topology
# mismatch (threads, sockets, memory) can't drain it.
SlurmdParameters=config_overrides
MailProg=/bin/true
NodeName=${node} NodeHostname=${node} NodeAddr=127.0.0.1 CPUs=${cpus} RealMemory=${mem_mb} State=UNKNOWN
PartitionName=debug Nodes=${node} Default=YES MaxTime=INFINITE State=UP
EOF

  export SLURM_CONF=${dir}/slurm.conf
  setsid "$(_slurm_test_bin slurmctld)" -D -f "${SLURM_CONF}" </dev/null >"${dir}/slurmctld.out" 2>&1 &
  _SLURM_TEST_SLURMCTLD_PID=$!
  setsid "$(_slurm_test_bin slurmd)" -D -f "${SLURM_CONF}" </dev/null >"${dir}/slurmd.out" 2>&1 &
  _SLURM_TEST_SLURMD_PID=$!
  _slurm_test_start_watchdog

  deadline=$((SECONDS + ${SLURM_TEST_START_TIMEOUT:-30}))
  while :; do
    if ! _slurm_test_alive "${_SLURM_TEST_SLURMCTLD_PID}" || ! _slurm_test_alive "${_SLURM_TEST_SLURMD_PID}"; then
      echo "one_node_cluster: a Slurm daemon exited during start-up" >&2
      break
    fi
    # "idle" exactly: "idle*" means not responding, "idle~" powered down.
    if scontrol ping 2>/dev/null | grep -q 'is UP' &&
      state=$(sinfo -h -n "${node}" -o %T 2>/dev/null) && [[ ${state} == idle ]]; then
      return 0
    fi
    if ((SECONDS >= deadline)); then
      echo "one_node_cluster: node ${node} not idle after ${SLURM_TEST_START_TIMEOUT:-30} s (state: ${state:-?})" >&2
      break
    fi
    sleep 0.25
  done
  _slurm_test_dump_logs
  slurm_cluster_stop
  return 1
}

# kill -0 alone also succeeds on a zombie (a daemon that died but that nobody
# has reaped yet). The state follows the last ')' of /proc/PID/stat, since the
# command name may contain anything.
_slurm_test_alive() {
  local stat
  stat=$(cat 2>/dev/null "/proc/$1/stat") || return 1
  stat=${stat##*) }
  [[ ${stat%% *} != Z ]]
}

# If the calling shell is SIGKILLed its EXIT trap never runs; this orphan-proof
# loop then does what slurm_cluster_stop would. slurm_cluster_stop kills it.
_slurm_test_start_watchdog() {
  local parent=$$
  (
    trap - EXIT INT TERM HUP
    while _slurm_test_alive "${parent}"; do sleep 1; done
    _slurm_test_cancel_all
    _slurm_test_kill "${_SLURM_TEST_SLURMD_PID}"
    _slurm_test_kill "${_SLURM_TEST_SLURMCTLD_PID}"
    _slurm_test_kill "${_SLURM_TEST_MUNGED_PID}"
    _slurm_test_kill_strays "${_SLURM_TEST_DIR}/slurm.conf"
  ) </dev/null >/dev/null 2>&1 &
  _SLURM_TEST_WATCHDOG_PID=$!
}

# TERM a pid we started, give it up to 10 s, then KILL; reap it.
_slurm_test_kill() {
  local pid=$1 i
  [[ -n ${pid} ]] || return 0
  kill -TERM "${pid}" 2>/dev/null || true
  for ((i = 0; i < 100; i++)); do
    _slurm_test_alive "${pid}" || break
    sleep 0.1
  done
  kill -KILL "${pid}" 2>/dev/null || true
  wait "${pid}" 2>/dev/null || true
}

# slurmd leaves running jobs' slurmstepd (and the job) alive when it stops,
# since jobs are meant to survive a slurmd restart; so cancel every job while
# the controller and munge still work. All jobs on this private cluster are
# ours. KillWait=2 keeps this to a few seconds.
_slurm_test_cancel_all() {
  local i
  [[ -n $(squeue -h -o %A 2>/dev/null) ]] || return 0
  scancel --quiet "--user=$(id -un)" 2>/dev/null || true
  for ((i = 0; i < 40; i++)); do
    [[ -n $(squeue -h -o %A 2>/dev/null) ]] || return 0
    sleep 0.25
  done
}

# Safety net after the daemons are gone: KILL any slurmstepd or job process
# of this cluster that outlived the cancel (e.g. if the controller was already
# dead, or a job child escaped proctrack/linuxproc by being reparented). They
# are recognised by environment, which /proc keeps as it was at exec: both
# inherit SLURM_CONF=<our conf>; job processes also carry SLURM_JOB_ID and our
# cluster name, which keeps the test shell itself (and its subshells) out even
# when it runs inside a job of a real cluster.
_slurm_test_kill_strays() {
  local conf=$1 proc pid comm var is_job is_ours
  local -a env
  for proc in /proc/[0-9]*; do
    pid=${proc#/proc/}
    [[ ${pid} != "$$" && ${pid} != "${BASHPID}" ]] || continue
    # (kernel threads and vanished processes have no readable environ)
    mapfile -d '' -t env 2>/dev/null <"${proc}/environ" || continue
    is_ours=0 is_job=0
    for var in "${env[@]}"; do
      case ${var} in
        "SLURM_CONF=${conf}") is_ours=1 ;;
        SLURM_JOB_ID=*) is_job=$((is_job | 1)) ;;
        SLURM_CLUSTER_NAME=defvoltest) is_job=$((is_job | 2)) ;;
      esac
    done
    ((is_ours)) || continue
    comm=$(cat 2>/dev/null "${proc}/comm") || continue
    if [[ ${comm} == slurmstepd ]] || ((is_job == 3)); then
      echo "one_node_cluster: killing leftover ${comm} (pid ${pid})" >&2
      kill -KILL "${pid}" 2>/dev/null || true
    fi
  done
}

# Stop exactly what slurm_cluster_start started. Idempotent, and always
# returns 0 so that under set -e an EXIT trap goes on to its other cleanup
# (bash keeps the script's own exit status regardless).
slurm_cluster_stop() {
  if [[ -n ${_SLURM_TEST_SLURMCTLD_PID} ]] && _slurm_test_alive "${_SLURM_TEST_SLURMCTLD_PID}"; then
    _slurm_test_cancel_all
  fi
  if [[ -n ${_SLURM_TEST_WATCHDOG_PID} ]]; then
    kill -KILL "${_SLURM_TEST_WATCHDOG_PID}" 2>/dev/null || true
    wait "${_SLURM_TEST_WATCHDOG_PID}" 2>/dev/null || true
    _SLURM_TEST_WATCHDOG_PID=""
  fi
  _slurm_test_kill "${_SLURM_TEST_SLURMD_PID}"
  _SLURM_TEST_SLURMD_PID=""
  _slurm_test_kill "${_SLURM_TEST_SLURMCTLD_PID}"
  _SLURM_TEST_SLURMCTLD_PID=""
  # Last: slurmctld/slurmd talk to munge while shutting down.
  _slurm_test_kill "${_SLURM_TEST_MUNGED_PID}"
  _SLURM_TEST_MUNGED_PID=""
  if [[ -n ${_SLURM_TEST_DIR} ]]; then
    _slurm_test_kill_strays "${_SLURM_TEST_DIR}/slurm.conf"
    _SLURM_TEST_DIR=""
  fi
  return 0
}

# slurm_wait_jobs TIMEOUT_SECONDS JOBID...: wait until none of the jobs (an
# array's id covers all its tasks; ID_N names one task) is pending, running or
# completing. Fails after the timeout, showing the queue.
slurm_wait_jobs() {
  local timeout=${1:?usage: slurm_wait_jobs TIMEOUT_SECONDS JOBID...}
  shift
  local deadline=$((SECONDS + timeout)) queue left id a f i
  while :; do
    left=""
    # squeue's default states are PD,R,CG (plus other live ones): exactly the
    # jobs that aren't finished. -r lists pending array tasks one per line.
    if queue=$(squeue -h -r -o '%A %F %i' 2>&1); then
      while read -r a f i; do
        [[ -n ${a} ]] || continue
        for id in "$@"; do
          if [[ ${id} == "${a}" || ${id} == "${f}" || ${id} == "${i}" ]]; then left+=" ${i}"; fi
        done
      done <<<"${queue}"
      [[ -z ${left} ]] && return 0
    else
      left=" (squeue failed: ${queue})"
    fi
    if ((SECONDS >= deadline)); then
      echo "slurm_wait_jobs: still waiting after ${timeout} s for:${left}" >&2
      squeue -r >&2 || true
      return 1
    fi
    sleep 0.25
  done
}
