#!/usr/bin/env bash
# A stickslip campaign as a Slurm batch job that survives its wall-time limit:
#
#   sbatch --ntasks=64 --time=24:00:00 cluster/campaign.sbatch SWEEP.json ARCHIVE.h5 [CAMPAIGN_OPTIONS...]
#
# CAMPAIGN_OPTIONS go to `stickslip campaign` as they are, e.g. --reuse OTHER.h5.
# Ahead of the limit Slurm sends USR1 to this script (--signal=B:USR1@600); the script passes it
# to mpirun, which forwards it to every rank; each running job saves its state at its next save
# point and the campaign exits with code 3. The script then requeues itself (--requeue), and the
# next allocation runs the same command, which resumes: finished jobs are skipped, interrupted
# ones go on from their checkpoints. After a lost rank (exit 128 + signal) or a full disk (exit
# 4) it does not requeue; submitting again resumes the same way (README, "When a campaign meets
# a fault"). Leave more lead time than one save interval takes
# (save_interval steps; 100000 at the paper's settings is a few minutes), and keep the lead plus
# 30 s below the time limit: Slurm sends the signal at its first time-limit check (every 30 s)
# within that span of the limit, and one sent before this script starts is lost.
#
# Several nodes (sbatch --nodes N --ntasks-per-node M): the archive, its ARCHIVE.h5.runs/ folder
# (run files and checkpoints) and the executable must be on a filesystem every node sees; only
# rank 0 writes the archive, each rank writes its own run and checkpoint files. Where that
# filesystem cannot lock (flock fails; HDF5's locking fails with it), the campaign refuses,
# naming the error; export HDF5_USE_FILE_LOCKING=FALSE to run it unlocked (README, "Several hosts").
#
#SBATCH --job-name=stickslip
#SBATCH --requeue
#SBATCH --signal=B:USR1@600
#SBATCH --open-mode=append
#SBATCH --output=stickslip-%j.log
set -u
sweep=${1:?usage: sbatch cluster/campaign.sbatch SWEEP.json ARCHIVE.h5}
archive=${2:?usage: sbatch cluster/campaign.sbatch SWEEP.json ARCHIVE.h5}
bin=${STICKSLIP_BIN:-${SLURM_SUBMIT_DIR:-.}/build/stickslip}
launcher=${STICKSLIP_LAUNCHER:-mpirun}   # or srun, where Open MPI was built with PMI support

echo "stickslip: job ${SLURM_JOB_ID:-?} (restart ${SLURM_RESTART_COUNT:-0}) on ${SLURM_JOB_NODELIST:-?}, ${SLURM_NTASKS:-1} ranks, $(date -u +%FT%TZ)"
[[ $(id -u) -eq 0 ]] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [[ $launcher == srun ]]; then
  srun "$bin" campaign "$sweep" -o "$archive" "${@:3}" &
else
  mpirun -np "${SLURM_NTASKS:-1}" "$bin" campaign "$sweep" -o "$archive" "${@:3}" &
fi
pid=$!
trap 'echo "stickslip: wall time is near, asking the campaign to save and stop"; kill -USR1 $pid' USR1 TERM
# `wait` returns early whenever a trapped signal arrives; wait again until the campaign is gone.
while :; do
  wait $pid; rc=$?
  kill -0 $pid 2>/dev/null || break
done
echo "stickslip: campaign exited with $rc"
if [[ $rc -eq 3 && -n ${SLURM_JOB_ID:-} ]]; then
  echo "stickslip: requeueing job $SLURM_JOB_ID to resume"
  scontrol requeue "$SLURM_JOB_ID"
elif [[ $rc -eq 4 ]]; then
  echo "stickslip: a file could not be written (a full disk?); not requeued: make room, then submit again to resume"
elif [[ $rc -eq 205 ]]; then
  # Open MPI lost a node's daemon ("ORTE has lost communication with a remote daemon").
  echo "stickslip: Open MPI lost a node (its log above names it); not requeued: submit again to resume"
elif [[ $rc -gt 128 ]]; then
  # Open MPI ended the job because a rank died. Not requeued, so that a rank that dies every
  # time (out of memory, say) cannot loop; a failed node is Slurm's own to requeue.
  echo "stickslip: a rank was lost (signal $((rc - 128))); not requeued: submit again to resume"
fi
exit $rc
