#!/usr/bin/env bash
# Host faults the suite does not run (README, "Several hosts"), by hand, on the namespace hosts
# of tests/netns_hosts.sh (as root). Each starts a 12-job campaign on ranks a:2,b:2, waits for a
# stored run, makes the fault and prints what followed, and how long it took (nothing asserted):
#
#   tests/host_faults_by_hand.sh BIN silent [SECONDS]  host b frozen (SIGSTOP) and its link cut,
#                                                      mpirun on c; watched SECONDS (90)
#   tests/host_faults_by_hand.sh BIN mpirun-host       mpirun on a, host a killed with it: how
#                                                      soon host b's processes end; resumed on b
#   tests/host_faults_by_hand.sh BIN slurm-node        sbatch --nodes 2 on the two-node Slurm,
#                                                      node b killed (its slurmd too)
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/.." && pwd)
source "$here/fault_test_helpers.sh"
source "$here/netns_hosts.sh"
fault_test_setup "${1:?usage: host_faults_by_hand.sh BIN silent|mpirun-host|slurm-node}" host_faults
fault=${2:?usage: host_faults_by_hand.sh BIN silent|mpirun-host|slurm-node}
at_exit() { hosts_down; }
hosts_up c a b
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
small_cell_sweep "$root/sweep.json" host-faults '"steps": 20000, "save_interval": 1000' \
  '"mu_d_pb": [0.2, 0.3], "mu_s_pb": 0.8' '[1, 2, 3, 4, 5, 6]'
log=$root/campaign.log
since() { echo "$(date +%s.%N) - $1" | bc | xargs printf "%.1f"; }
names_on() { ps -o comm= -p "$(host_pids "$1" | paste -sd,)" | sort | uniq -c | awk '{printf " %s x%s", $2, $1}'; }
wait_for_a_run() { for _ in $(seq 1200); do (($(stored "$root/a.h5.runs") >= 1)) && return; sleep 0.05; done; }

case $fault in
  silent)
    on_host c mpirun --oversubscribe --host a:2,b:2 "$bin" campaign "$root/sweep.json" -o "$root/a.h5" > "$log" 2>&1 &
    pid=$!
    wait_for_a_run
    kill -STOP $(host_pids b)
    ip link set "ssv${netns_tag}b" down
    t0=$(date +%s.%N)
    while kill -0 $pid 2>/dev/null && (($(date +%s) - ${t0%.*} < ${3:-90})); do sleep 1; done
    if kill -0 $pid 2>/dev/null; then echo "mpirun still running $(since "$t0") s after host b went silent"
    else wait $pid; echo "mpirun exited $? $(since "$t0") s after host b went silent"; fi
    grep "progress \[" "$log" | tail -1
    ;;
  mpirun-host)
    on_host a mpirun --oversubscribe --host a:2,b:2 "$bin" campaign "$root/sweep.json" -o "$root/a.h5" > "$log" 2>&1 &
    wait_for_a_run
    echo "on host b:$(names_on b)"
    t0=$(date +%s.%N)
    kill_host a
    while [[ -n $(host_pids b) ]] && (($(date +%s) - ${t0%.*} < 60)); do sleep 0.05; done
    echo "host a killed with mpirun: host b has $(host_pids b | wc -l) processes left $(since "$t0") s after"
    on_host b mpirun --oversubscribe --host b:2 "$bin" campaign "$root/sweep.json" -o "$root/a.h5" > "$root/resume.log" 2>&1
    echo "resumed on b: exit $?, $(grep -oE '[0-9]+ stored, [0-9]+ to run' "$root/resume.log")"
    "$python" "$here/runs_per_host.py" "$root/a.h5"
    ;;
  slurm-node)
    slurm_up "$root/slurm" || exit 1
    cd "$root"
    job=$(on_host c sbatch --parsable --nodes=2 --ntasks-per-node=2 --time=5 --output="$log" \
      --export=ALL,STICKSLIP_BIN="$bin" "$src/cluster/campaign.sbatch" "$root/sweep.json" "$root/a.h5")
    wait_for_a_run
    echo "on node b:$(names_on b)"
    t0=$(date +%s.%N)
    kill_host b
    while ! grep -q "campaign exited" "$log" && (($(date +%s) - ${t0%.*} < 120)); do sleep 0.1; done
    echo "node b killed: the batch script said '$(grep -o 'campaign exited.*' "$log")' $(since "$t0") s after"
    on_host c scontrol show job "$job" | grep -oE "JobState=[A-Z]+|ExitCode=[0-9:]+" | paste -sd' '
    ;;
  *) echo "unknown fault $fault"; exit 2 ;;
esac
grep -vE ' progress \[|^ *$|^-+$' "$log" | tail -n 14 | sed 's/^/    /'
