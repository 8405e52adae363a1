#!/usr/bin/env bash
# Not a test: how much of the machine a campaign uses. Compares
#   N side-by-side `stickslip run`s of N jobs (started together in the background, then waited),
#   `mpirun -np N stickslip campaign` of a sweep of N x K jobs of the same size,
# and prints ratio = (jobs/s of the campaign) / (jobs/s of the side-by-side runs). 1.0 means the
# campaign keeps N cores as busy as N independent runs do; a master that only waits, or one that
# busy-polls a core its workers need, shows as a ratio well below 1.
#
#   tests/throughput_bench.sh BUILD/stickslip        (N=2 K=3 STEPS=120000 by default: ~10 s jobs)
#   N=4 K=2 STEPS=60000 tests/throughput_bench.sh BUILD/stickslip
set -euo pipefail

n=${N:-2} k=${K:-3} steps=${STEPS:-120000}
python=/usr/bin/python3
root=$(mktemp -d /tmp/throughput_bench.XXXXXX)
trap 'rm -rf "$root"' EXIT
cp "$1" "$root/stickslip"
bin=$root/stickslip
mpirun=(mpirun -np "$n" --oversubscribe)
[[ $(id -u) == 0 ]] && mpirun+=(--allow-run-as-root)
now() { date +%s.%N; }

point='"mu_d_pb": 0.3, "mu_s_pb": 0.6'
settings='"phi": 0.7, "steps": '$steps', "velocity_iterations": 10,
  "position_iterations": 5,
  "cell": {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
           "outer": {"radius": 10.0, "count": 80, "side": 0.683}, "intruder_orbit_radius": 7.0}'
for seed in $(seq "$n"); do
  echo "{$settings, $point, \"seed\": $seed}" > "$root/job$seed.json"
done
cat > "$root/sweep.json" <<JSON
{"name": "throughput", "seeds": $((n * k)),
 "defaults": {$settings},
 "grids": [{$point}]}
JSON

echo "machine: $(nproc) cores; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "jobs: small cell (164 grains), $steps steps each"

# side_by_side LABEL: the N single runs started together; prints "wall user+sys" seconds.
side_by_side() {
  local t0 t1 p pids=()
  t0=$(now)
  for seed in $(seq "$n"); do
    /usr/bin/time -f "%U %S" -o "$root/time-$1-$seed" \
      "$bin" run "$root/job$seed.json" -o "$root/single-$1-$seed.h5" > "$root/single-$1-$seed.log" 2>&1 &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p"; done
  t1=$(now)
  awk -v a="$t0" -v b="$t1" '{cpu += $1 + $2} END {print b - a, cpu}' "$root"/time-"$1"-*
}

# Side-by-side before and after the campaign: a machine whose load changes shows as two numbers.
read -r t_before cpu_before <<< "$(side_by_side before)"
t0=$(now)
/usr/bin/time -f "%U %S" -o "$root/time-campaign" "${mpirun[@]}" "$bin" campaign "$root/sweep.json" \
  -o "$root/campaign.h5" > "$root/campaign.log" 2>&1 || { tail -20 "$root/campaign.log"; exit 1; }
t1=$(now)
t_campaign=$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')
cpu_campaign=$(awk '{print $1 + $2}' "$root/time-campaign")
read -r t_after cpu_after <<< "$(side_by_side after)"

"$python" - "$root" "$n" "$k" "$t_before" "$t_after" "$t_campaign" "$cpu_before" "$cpu_after" "$cpu_campaign" <<'PY'
import glob, sys, h5py
root, n, k = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
t_before, t_after, t_campaign, cpu_before, cpu_after, cpu_campaign = map(float, sys.argv[4:10])
single_wall = [next(iter(h5py.File(p, "r")["runs"].values())).attrs["wall_seconds"]
               for p in glob.glob(f"{root}/single-*.h5")]
runs = h5py.File(f"{root}/campaign.h5", "r")["runs"]
camp_wall = [r.attrs["wall_seconds"] for r in runs.values()]
ranks = sorted({int(r.attrs["rank"]) for r in runs.values()})
assert len(runs) == n * k, len(runs)
t_single = (t_before + t_after) / 2
rate_single, rate_campaign = n / t_single, n * k / t_campaign
print(f"{n} side-by-side runs:    {t_before:7.2f} s before, {t_after:.2f} s after the campaign, for {n} jobs"
      f" = {rate_single:.4f} jobs/s (mean)")
print(f"mpirun -np {n} campaign: {t_campaign:7.2f} s for {n * k} jobs = {rate_campaign:.4f} jobs/s   (ranks {ranks})")
print(f"per-job simulation wall: side by side {min(single_wall):.2f}-{max(single_wall):.2f} s,"
      f" in the campaign {min(camp_wall):.2f}-{max(camp_wall):.2f} s")
for rank in ranks:
    walls = [r.attrs["wall_seconds"] for r in runs.values() if int(r.attrs["rank"]) == rank]
    print(f"  rank {rank}: {len(walls)} jobs, simulation wall {sum(walls) / len(walls):.2f} s each")
print(f"CPU (user+sys) per job: side by side {(cpu_before + cpu_after) / (2 * n):.2f} s,"
      f" campaign {cpu_campaign / (n * k):.2f} s (mpirun and every rank included)")
print(f"ideal campaign time at the side-by-side rate: {n * k / rate_single:.2f} s")
print(f"throughput ratio (campaign / side-by-side): {rate_campaign / rate_single:.3f}")
if abs(t_before - t_after) > 0.2 * t_single:
    print("WARNING: the side-by-side times before and after differ by more than 20%: the machine's load changed")
PY
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
