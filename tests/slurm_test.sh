#!/usr/bin/env bash
# A real one-node Slurm cluster: a campaign submitted with sbatch under a time limit that cuts it
# mid-run is told to save (USR1 ahead of the limit), requeues itself, resumes in its next
# allocation, and ends with an archive equal run by run to an uninterrupted campaign's.
# Needs Debian's slurm-wlm and munge (installed by .ci/setup) and root.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:?usage: slurm_test.sh BIN}
work=$(mktemp -d /tmp/stickslip_slurm.XXXXXX)
cleanup() {
  scancel --full --quiet -u root 2>/dev/null || true
  "$src/cluster/local-slurm" stop "$work/slurm" || true
  pkill -KILL -f "$work" 2>/dev/null || true
}
trap cleanup EXIT

eval "$("$src/cluster/local-slurm" start "$work/slurm")"
sinfo

cat > "$work/sweep.json" <<JSON
{"name": "slurm_test", "seeds": 4,
 "defaults": {"mu_d_pb": 0.36, "mu_s_pb": 1.0, "steps": 300000, "save_interval": 10000,
   "velocity_iterations": 10, "position_iterations": 5,
   "cell": {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
            "outer": {"radius": 10.0, "count": 80, "side": 0.683}, "intruder_orbit_radius": 7.0}},
 "grids": [{"phi": [0.70, 0.74]}],
 "analysis": {"skip_revolutions": 0.0, "min_stick_duration": 1.0}}
JSON

# The uninterrupted reference first, on the same 2 cores the Slurm job will have.
echo "== reference: the same campaign, uninterrupted"
[[ $(id -u) -eq 0 ]] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun -np 2 "$bin" campaign "$work/sweep.json" -o "$work/reference.h5" 2>&1 | tail -1

# USR1 20 s ahead of the 1-minute limit. Slurm sends it at the first of its time-limit checks
# (every 30 s or more) that falls within lead + 30 s of the limit, marks it sent whether or not
# it arrived, and slurmd drops a signal for a batch step that has not started yet. So the lead
# plus 30 s must stay below the limit: at 40 s it did not, and (in CI and once here) a check right after
# the job's allocation spent the signal before the script began, leaving the limit to kill the
# campaign. At 20 s the signal comes 10 to about 50 s into the job (checks have lagged to 42 s
# here under load); 8 jobs of ~21 s (CI, 2026-12-22) or ~37 s (this machine) on 2 ranks
# outlast that.
echo "== sbatch with a 1-minute limit; USR1 20 s ahead of it"
cd "$work"
job=$(sbatch --parsable --ntasks=2 --time=1 --signal=B:USR1@20 --output="$work/slurm-%j.log" \
  --export=ALL,STICKSLIP_BIN="$bin" "$src/cluster/campaign.sbatch" "$work/sweep.json" "$work/archive.h5")
echo "submitted job $job"
deadline=$(( $(date +%s) + 480 ))
extended=0
log=$work/slurm-$job.log
while squeue -h -j "$job" 2>/dev/null | grep -q .; do
  if (( $(date +%s) > deadline )); then echo "FAIL: job $job still queued after 8 minutes"; squeue; cat "$work"/slurm-*.log; exit 1; fi
  # Once cut and requeued, give the next allocation room to finish. Slurm holds a requeued job
  # cred_expire + 1 s (11 s on local-slurm) before it starts again: a start sooner, forced with
  # StartTime=now, was once killed ("Job credential revoked": the old allocation's credential
  # was revoked in the same second the new one was made).
  if (( ! extended )) && grep -q "requeueing job $job" "$log" 2>/dev/null \
     && squeue -h -j "$job" -o %T | grep -q PENDING; then
    scontrol update JobId="$job" TimeLimit=10
    extended=1
  fi
  sleep 1
done
cat "$log"

grep -q "requeueing job $job" "$log" || { echo "FAIL: the time limit did not cut the campaign (no requeue)"; exit 1; }
grep -q "restart 1" "$log" || { echo "FAIL: the requeued job did not run again"; exit 1; }
grep -q "campaign exited with 0" "$log" || { echo "FAIL: the campaign did not finish after requeue"; exit 1; }
/usr/bin/python3 "$src/tests/compare_archives.py" "$work/reference.h5" "$work/archive.h5"
h5dump -H "$work/archive.h5" > /dev/null
echo "slurm test ok: cut by the time limit, requeued, resumed, archive equal to the uninterrupted one"
