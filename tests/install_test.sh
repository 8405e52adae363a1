#!/usr/bin/env bash
# A release's basics: `cmake --install BUILD --prefix P` gives a P/bin/stickslip that runs on its
# own, and the Python tools as P/bin/stickslip-figures and the rest. Its --version names the software's version, the git commit and the Box2D package's
# version (Debian's, not Box2D's own b2_version, which says 2.4.0), and a short job runs.
#
#   tests/install_test.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d /tmp/stickslip_install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix/install.log"
bin=$prefix/bin/stickslip
[[ -x $bin ]] || { echo "FAIL: no executable $bin"; cat "$prefix/install.log"; exit 1; }

version=$("$bin" --version)
echo "$version"
box2d=$(dpkg-query -W -f='${Version}' libbox2d-dev)
box2d=${box2d%%-*}   # 2.4.1-3 -> 2.4.1
project=$(sed -nE 's/^project\(stickslip VERSION ([0-9.]+).*/\1/p' "$(dirname "$0")/../CMakeLists.txt")
[[ $version =~ ^stickslip\ $project\ \(git\ [0-9a-f]{12}(-modified)?\),\ Box2D\ $box2d,\ HDF5\ [0-9]+\.[0-9]+\.[0-9]+$ ]] \
  || { echo "FAIL: --version does not name version $project, a commit and Box2D $box2d: $version"; exit 1; }

cd "$prefix"
echo '{"phi": 0.7724, "mu_d_pb": 0.36, "mu_s_pb": 1.0, "seed": 1, "steps": 200}' > job.json
"$bin" run job.json -o run.h5 > run.log 2>&1 || { echo "FAIL: the installed stickslip cannot run a job"; cat run.log; exit 1; }
h5dump -a /version run.h5 | grep -q "\"$project\"" || { echo "FAIL: the run file does not name version $project"; exit 1; }
# The Python tools come along, and run from the prefix alone (Debian's python3, nothing else).
"$prefix/bin/stickslip-figures" run.h5 -o figures > figures.log 2>&1 \
  || { echo "FAIL: the installed stickslip-figures cannot draw"; cat figures.log; exit 1; }
ls figures/timeseries_*.png > /dev/null || { echo "FAIL: stickslip-figures drew no time series"; exit 1; }
for tool in stickslip-method-chart stickslip-movie stickslip-validation; do
  "$prefix/bin/$tool" --help > /dev/null || { echo "FAIL: the installed $tool does not start"; exit 1; }
done
echo "install ok: $bin and the Python tools"
