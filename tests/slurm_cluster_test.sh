#!/usr/bin/env bash
# Slurm in the suite, once: two nodes where network namespaces can be made
# (slurm_two_node_test.sh), else one node on this host (slurm_test.sh). Both sbatch
# cluster/campaign.sbatch under a time limit that cuts it, requeue, resume and end equal to an
# uninterrupted campaign; the two-node one also puts a rank on each node. One of them, not both:
# each waits out Slurm's 1-minute limit, and the suite stays well under 20 minutes.
#   tests/slurm_cluster_test.sh BUILD/stickslip
here=$(cd "$(dirname "$0")" && pwd)
"$here/slurm_two_node_test.sh" "$1"
rc=$?
if ((rc == 77)); then
  echo "slurm: two nodes cannot be made here (above); the one-node cluster instead"
  exec "$here/slurm_test.sh" "$1"
fi
exit $rc
