# Sourced by the launchers beside it: sets $python to Debian's python3 when there is one (it
# has python3-matplotlib, python3-h5py), else the first python3 on PATH, and puts this folder,
# which holds the stickslip_plots package, first on PYTHONPATH.
if [[ -x /usr/bin/python3 ]]; then
  python=/usr/bin/python3
else
  python=python3
fi
export PYTHONPATH="$here${PYTHONPATH:+:$PYTHONPATH}"
