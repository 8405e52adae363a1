# Killing a campaign as a machine failure would, for the kill and soak tests (sourced, not run).
#
# Start the campaign with `setsid mpirun ...`: the session's id is mpirun's pid, and every rank
# is in that session, though Open MPI gives each rank a process group of its own (so killing
# mpirun's group would leave the ranks running for a moment, and killing mpirun alone leaves
# them for about a second). These kill every process of the session by pid, at once.

# The live processes of session SID other than its leader.
session_pids() { ps -eo pid=,sid=,stat= | awk -v s="$1" '$2 == s && $1 != s && $3 !~ /^Z/ {print $1}'; }

# kill_session SID [PIDS]: SIGKILL to the leader and every process of the session (or PIDS,
# listed beforehand so the kill goes out without a ps in between), in one kill(1); then again
# to any process forked meanwhile, until the session is empty. Reaps the leader.
kill_session() {
  local sid=$1 left
  shift
  kill -KILL "$sid" "$@" $( (($#)) || session_pids "$sid") 2>/dev/null
  wait "$sid" 2>/dev/null
  for _ in $(seq 100); do
    left=$(session_pids "$sid")
    [[ -z $left ]] && return 0
    kill -KILL $left 2>/dev/null
    sleep 0.05
  done
  echo "WARNING: processes of session $sid survived SIGKILL: $(session_pids "$sid")"
  return 1
}

# rank_pid SID RANK: the pid of MPI rank RANK in session SID (Open MPI puts the rank in each
# process's environment), or nothing.
rank_pid() {
  local p
  for p in $(session_pids "$1"); do
    tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2" && echo "$p" && return 0
  done
  return 1
}
