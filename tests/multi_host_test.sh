#!/usr/bin/env bash
# A campaign across hosts (README, "Several hosts"): three hosts made of network namespaces on
# one bridge (tests/netns_hosts.sh), c the head node that runs mpirun, a and b with 2 ranks each
# (`--host a:2,b:2`), launched by cluster/netns-agent in place of ssh, TCP on the bridge's
# subnet only, the archive on the file system they share.
#   1. The campaign completes with runs stored by both hosts and equals the one-host campaign.
#   2. Every process of a host killed at once mid-campaign, host b (workers) and then host a
#      (the master, rank 0): mpirun ends non-zero naming the lost host, leaves no process on
#      any host, every stored run is intact, and the same campaign on the remaining host alone
#      resumes to the reference, run by run and bit for bit.
#
#   tests/multi_host_test.sh BUILD/stickslip
#
# Prints the runs each host stored and the time from a host's loss to mpirun's exit (not
# asserted; a hang fails after 120 s). Exit 77 where namespaces cannot be made. KEEP=1 keeps
# the temporary folder.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
source "$here/fault_test_helpers.sh"
source "$here/netns_hosts.sh"
fault_test_setup "$1" multi_host
at_exit() { hosts_down; }
hosts_up c a b
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
per_host=("$python" "$here/runs_per_host.py")
# mpirun on host HOST, the ranks on HOSTS (e.g. a:2,b:2), the campaign on the shared folder.
campaign_on() {
  local host=$1 hosts=$2
  shift 2
  on_host "$host" mpirun --oversubscribe --host "$hosts" \
    "$bin" campaign "$root/sweep.json" "$@"
}

# 12 jobs of about 2 s alone, three waves on 4 ranks, with save points every 1000 steps.
small_cell_sweep "$root/sweep.json" multi-host '"steps": 20000, "save_interval": 1000' \
  '"mu_d_pb": [0.2, 0.3], "mu_s_pb": 0.8' '[1, 2, 3, 4, 5, 6]'
echo "== the reference: one host, 4 ranks"
campaign_on a a:4 -o "$root/ref.h5" > "$root/ref.log" 2>&1 \
  || { tail "$root/ref.log"; fail "the one-host campaign failed"; fault_test_end ""; }

echo "== mpirun on c, ranks on a:2,b:2"
t0=$(date +%s.%N)
campaign_on c a:2,b:2 -o "$root/two.h5" > "$root/two.log" 2>&1 \
  || { tail "$root/two.log"; fail "the campaign across two hosts failed"; }
printf "    done in %.1f s\n" "$(echo "$(date +%s.%N) - $t0" | bc)"
"${per_host[@]}" "$root/two.h5" --expect a --expect b | sed 's/^/    /'
((PIPESTATUS[0] == 0)) || fail "runs from only one host"
"${compare[@]}" --campaign "$root/ref.h5" "$root/two.h5" || fail "the two-host archive differs from the one-host one"

jobs_mid_way() {
  ls "$1" 2>/dev/null | sed -nE 's/^([0-9a-f]{16})\.checkpoint\.h5$/\1/p' |
    while read -r id; do [[ -e $1/$id.h5 ]] || echo "$id"; done | wc -l
}
for lost in b a; do
  left=$([[ $lost == a ]] && echo b || echo a)
  what=$([[ $lost == a ]] && echo "the master's host" || echo "a worker's host")
  dir=$root/lost-$lost
  mkdir -p "$dir"
  log=$dir/campaign.log
  campaign_on c a:2,b:2 -o "$dir/a.h5" --checkpoint-seconds 0.2 > "$log" 2>&1 &
  pid=$!
  # A run stored, and three jobs mid-way (a checkpoint, no run file), as lost_rank waits.
  seen=0
  for _ in $(seq 1200); do
    (($(jobs_mid_way "$dir/a.h5.runs") >= 3 && $(stored "$dir/a.h5.runs") >= 1)) && { seen=1; break; }
    kill -0 $pid 2>/dev/null || break
    sleep 0.05
  done
  ((seen)) || { fail "host $lost: never a stored run with every rank mid-job"; wait $pid; continue; }
  stored_before=$(stored "$dir/a.h5.runs")
  victims=$(ps -o comm= -p "$(host_pids "$lost" | paste -sd,)" | sort | uniq -c | awk '{printf "%s%s x%s", (NR > 1 ? ", " : ""), $2, $1}')
  t0=$(date +%s.%N)
  kill_host "$lost"
  timeout 120 tail --pid=$pid -s 0.05 -f /dev/null || fail "host $lost: mpirun had not ended 120 s after the host was lost"
  rc=0
  wait $pid || rc=$?
  t1=$(date +%s.%N)
  for _ in $(seq 40); do  # the survivors' checker processes end as their sockets close
    survivors=$(host_pids c; host_pids a; host_pids b)
    [[ -z $survivors ]] && break
    sleep 0.05
  done
  [[ -z $survivors ]] || { fail "host $lost: processes left running after mpirun exited: $survivors"; kill_host a; kill_host b; kill_host c; }
  printf -- "--- host %s (%s) lost: SIGKILL to %s; %s run file(s) stored; mpirun exited %s after %.1f s\n" \
    "$lost" "$what" "$victims" "$stored_before" "$rc" "$(echo "$t1 - $t0" | bc)"
  grep -vE ' progress \[|^ *$|^-+$' "$log" | tail -n 12 | sed 's/^/    /'
  ((rc != 0)) || fail "host $lost: mpirun exited 0 after a host was lost"
  grep -qE "on node $lost\b" "$log" || fail "host $lost: mpirun's message does not name host $lost"
  check_stored_runs "$dir/a.h5.runs" "$root/ref.h5" "host $lost"
  campaign_on "$left" "$left:2" -o "$dir/a.h5" > "$dir/resume.log" 2>&1 \
    || fail "host $lost: the resume on host $left failed: $(tail -3 "$dir/resume.log")"
  echo "    resumed on host $left: $(grep -oE '[0-9]+ stored, [0-9]+ to run' "$dir/resume.log"), $(grep -c 'resuming from the checkpoint' "$dir/resume.log") job(s) from a checkpoint"
  "${per_host[@]}" "$dir/a.h5" --expect "$left" | sed 's/^/    after the resume: /'
  "${compare[@]}" --campaign "$root/ref.h5" "$dir/a.h5" || fail "host $lost: the resumed archive differs from the reference"
done

fault_test_end "PASS: across hosts a and b the campaign equals the one-host one; a lost worker host and a lost master host each ended mpirun naming the host, and each resumed on the other host to the reference"
