#!/usr/bin/env bash
# A real two-node Slurm cluster (README, "Several hosts"): hosts c, a and b made of network
# namespaces (tests/netns_hosts.sh); slurmctld on c, a slurmd on each of a and b
# (cluster/local-slurm with hosts). `sbatch --nodes 2 cluster/campaign.sbatch` under a time
# limit that cuts it mid-run puts one rank on each node, is told to save (USR1 ahead of the
# limit), requeues itself and resumes on both nodes: both store runs after the requeue, and the
# archive equals, run by run, an uninterrupted campaign's on one host.
# Needs Debian's slurm-wlm and munge (installed by .ci/setup) and root; exit 77 where
# namespaces cannot be made. KEEP=1 keeps the temporary folder.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/.." && pwd)
source "$here/fault_test_helpers.sh"
source "$here/netns_hosts.sh"
fault_test_setup "$1" slurm_two_node
at_exit() { hosts_down; }
hosts_up c a b
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
slurm_up "$root/slurm" || { fail "the two-node Slurm did not start"; fault_test_end ""; }
on_host c sinfo -N

# The sweep of the one-node slurm test (8 jobs of ~21-37 s on 2 ranks: they outlast the signal).
small_cell_sweep "$root/sweep.json" slurm-two-node '"mu_d_pb": 0.36, "mu_s_pb": 1.0, "steps": 300000, "save_interval": 10000' \
  '"phi": [0.70, 0.74]' '4'
echo "== reference: the same campaign on one host, 2 ranks, uninterrupted"
on_host a mpirun -np 2 --host a:2 "$bin" campaign "$root/sweep.json" -o "$root/reference.h5" > "$root/ref.log" 2>&1 \
  || { tail "$root/ref.log"; fail "the reference campaign failed"; fault_test_end ""; }

# A 1-minute limit, USR1 20 s ahead of it (tests/slurm_test.sh says why these numbers).
echo "== sbatch --nodes 2 with a 1-minute limit; USR1 20 s ahead of it"
cd "$root"
job=$(on_host c sbatch --parsable --nodes=2 --ntasks-per-node=1 --time=1 --signal=B:USR1@20 \
  --output="$root/slurm-%j.log" --export=ALL,STICKSLIP_BIN="$bin" \
  "$src/cluster/campaign.sbatch" "$root/sweep.json" "$root/archive.h5")
echo "submitted job $job"
log=$root/slurm-$job.log
deadline=$(($(date +%s) + 480))
extended=0
while on_host c squeue -h -j "$job" 2>/dev/null | grep -q .; do
  if (($(date +%s) > deadline)); then
    fail "job $job still queued after 8 minutes"; on_host c squeue; cat "$log"; fault_test_end ""
  fi
  # Once requeued, room for the next allocation to finish (as in tests/slurm_test.sh).
  if ((!extended)) && grep -q "requeueing job $job" "$log" 2>/dev/null \
     && on_host c squeue -h -j "$job" -o %T | grep -q PENDING; then
    on_host c scontrol update JobId="$job" TimeLimit=10
    extended=1
  fi
  sleep 1
done
cat "$log"

grep -q "requeueing job $job" "$log" || fail "the time limit did not cut the campaign (no requeue)"
grep -qE "restart 1\) on a,b, 2 ranks" "$log" || fail "the requeued job did not run again on both nodes"
grep -q "campaign exited with 0" "$log" || fail "the campaign did not finish after the requeue"
"${compare[@]}" --campaign "$root/reference.h5" "$root/archive.h5" || fail "the archive differs from the uninterrupted one"
echo "runs stored, by host:"
"$python" "$here/runs_per_host.py" "$root/archive.h5" --expect a --expect b | sed 's/^/    /'
((PIPESTATUS[0] == 0)) || fail "not both nodes stored runs"
resumed=$(sed -nE 's/^stickslip: job .* \(restart 1\) on .*, ([0-9T:-]+Z)$/\1/p' "$log")
echo "runs stored after the requeue ($resumed), by host:"
"$python" "$here/runs_per_host.py" "$root/archive.h5" --ended-after "$resumed" --expect a --expect b | sed 's/^/    /'
((PIPESTATUS[0] == 0)) || fail "the resumed job did not store runs on both nodes"
fault_test_end "PASS: two-node Slurm: ranks on a and b, cut by the time limit, requeued, resumed on both, archive equal to the uninterrupted one"
