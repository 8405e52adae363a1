#!/usr/bin/env bash
# Rebuilds studies/validation from nothing: studies/validation/sweeps/validation.json as campaigns
# (resumable: the same command goes on where it stopped), stage by stage, then the table and
# figure from every stage's archive read as one.
#   studies/validation/rebuild.sh [CAMPAIGN_DIR [RANKS [LANES]]]   run, then draw
#   studies/validation/rebuild.sh --draw-only [CAMPAIGN_DIR]        draw what is stored
# LANES (default 1) runs that many of stage 2's archives at once, each on RANKS / LANES ranks. A
# stage's reference takes about 60% of its core-time, so a stage on 2 ranks leaves one idle for
# its last hour; 2 lanes of 1 rank each keep both busy. Stage 1's archive (40 jobs) runs after
# the lanes, on all RANKS: no archive is left to run beside it.
# Stage 2 is the two points beside the stick-slip one (phi 0.7724 at mu_d_pb 0.05, and 0.648),
# one archive per point and seed (5 jobs, the same job ids as the whole sweep's): a campaign
# folder lost in between costs one stage, not the 44 core-hours of the whole, and each stage's
# slim copy is committed. phi 0.7724 at mu_d_pb 0.05, seed 1, went first: there the paper
# sweep's intruder sticks where the paper's flows (claim 13), and the reference on the same
# packing sticks too, so the default method is not the cause. phi 0.648's four seeds come next:
# one such stage fits a session on 2 cores (about 2 h, its reference's), a phi 0.7724 one does
# not (its reference alone takes about 3.5 h), and four of them give the point its verdict; then
# phi 0.7724's seeds 2-4. Stage 1, the stick-slip point (40
# jobs; seeds 1 and 2 first, stage 1a), extends one archive, validation.h5, as it did when it
# ran on 2026-12-18; that archive was lost, its table is kept in stage1_2026-12-18/, and it runs
# again last.
# A run longer than a session (phi 0.7724's references) survives a lost campaign folder through
# its checkpoint: each unfinished job's is kept in checkpoints/<archive>/ beside the slim copies
# (committed at a stop), and a stage whose folder has no run files resumes from them.
# VALIDATION_RESULTS names another folder for the table, slim copies and checkpoints.
# against_default/ holds the same table with the default as the reference.
set -euo pipefail
# Read whole before anything runs: bash reads a script as it goes, and this one runs for hours,
# so an edit meanwhile would have it run whatever then stands at its place in the file.
{
top=$(cd "$(dirname "$0")/../.." && pwd)
draw_only=false
[[ ${1:-} == --draw-only ]] && { draw_only=true; shift; }
dir=${1:-$top/../campaigns}
ranks=${2:-$(nproc)}
lanes=${3:-1}
[[ $lanes =~ ^[1-9][0-9]*$ ]] && ((ranks % lanes == 0)) \
  || { echo "rebuild: LANES ($lanes) must divide RANKS ($ranks)" >&2; exit 2; }
results=${VALIDATION_RESULTS:-$top/studies/validation}
mkdir -p "$dir"
# The stages, in the order they run: each line a stage's sweep (cut from the whole one, written
# to $dir) and the archive it extends.
mapfile -t stages < <(python3 - "$top/studies/validation/sweeps/validation.json" "$dir" <<'PY'
import json, sys
whole = json.load(open(sys.argv[1]))


def cut(phi, mu_d_pb, seeds, name, archive, what):
    grids = []
    for g in whole["grids"]:
        if g["phi"] == phi and mu_d_pb in (g["mu_d_pb"] if isinstance(g["mu_d_pb"], list) else [g["mu_d_pb"]]):
            g = dict(g, mu_d_pb=mu_d_pb)
            if g not in grids:
                grids.append(g)
    sweep = dict(whole, grids=grids, seeds=seeds, description=what + " " + whole["description"])
    json.dump(sweep, open(f"{sys.argv[2]}/{name}.json", "w"), indent=1)
    print(name, archive)


for phi, mu_d_pb, seed in [(0.7724, 0.05, 1)] + [(0.648, 0.36, s) for s in (1, 2, 3, 4)] \
        + [(0.7724, 0.05, s) for s in (2, 3, 4)]:
    name = f"validation_2_phi{phi:g}_mu_d{mu_d_pb:g}_seed{seed}"
    cut(phi, mu_d_pb, [seed], name, name, f"Stage 2 of the validation: phi {phi:g}, mu_d_pb {mu_d_pb:g}, seed {seed}.")
cut(0.7724, 0.36, [1, 2], "validation_stage1a", "validation", "Stage 1a of the validation: its stick-slip point, seeds 1 and 2.")
cut(0.7724, 0.36, [1, 2, 3, 4], "validation_stage1", "validation", "Stage 1 of the validation: its stick-slip point only.")
PY
)
((${#stages[@]})) || { echo "rebuild: no stages cut from $top/studies/validation/sweeps/validation.json" >&2; exit 1; }
archives=$(printf '%s\n' "${stages[@]}" | cut -d' ' -f2 | awk '!seen[$0]++')
# Keeps the checkpoints of each archive's unfinished jobs in $results/checkpoints/<archive>/, in
# place of those kept before; an archive with no run files here keeps what it had.
keep_checkpoints() {
  local name f id runs kept
  for name in $archives; do
    runs=$dir/$name.h5.runs kept=$results/checkpoints/$name
    [[ -d $runs ]] || continue
    rm -rf "$kept"
    # A save by a build before the checkpoint-name fix (CHANGELOG) renamed a job's last checkpoint
    # to .prev before it renamed the new one in: a job caught in between (a draw beside the
    # campaign) has only its .prev, and so has one whose checkpoint was renamed away after the
    # listing, before cp opened it. Its .prev is kept.
    for f in "$runs"/*.checkpoint.h5 "$runs"/*.checkpoint.h5.prev; do
      id=${f##*/} id=${id%%.*}
      [[ -e $f && ! -e $runs/$id.h5 && ! -e $kept/$id.checkpoint.h5 ]] || continue
      mkdir -p "$kept"
      cp -p "$f" "$kept/$id.checkpoint.h5" 2> /dev/null || rm -f "$kept/$id.checkpoint.h5"
    done
  done
  rmdir "$results/checkpoints" 2> /dev/null || true
}
if ! $draw_only; then
  # A stage with nothing left to run is passed over: the archive may already hold a later one,
  # and a sweep that shrinks is refused. So is a stage whose slim copy holds every job done
  # while the campaign folder holds none of it (the folder was lost after it ran); one only partly
  # done there takes the done runs its slim copy holds (--reuse) instead of running them again.
  run_stage() {  # SWEEP ARCHIVE RANKS
    local plan rc sweep=$dir/$1.json archive=$dir/$2.h5 slim=$results/archives/$2.h5 kept=$results/checkpoints/$2
    local from_slim=()
    [[ -f $slim ]] && from_slim=(--reuse "$slim")
    plan=$("${STICKSLIP_BIN:-$top/build/stickslip}" campaign "$sweep" -o "$archive" --dry-run "${from_slim[@]}") || return
    if [[ ! -e $archive.runs ]] && grep -oE '^[0-9a-f]{16} ' <<<"$plan" \
         | "${STICKSLIP_BIN:-$top/build/stickslip}" slim --all-done "$slim" --jobs - 2> /dev/null; then
      echo "rebuild: $1: every job is done in its committed slim copy: not run again"
      return 0
    fi
    grep -q ' to run$' <<<"$plan" || return 0
    if [[ ! -e $archive.runs && -d $kept ]]; then
      mkdir -p "$archive.runs" && cp -p "$kept"/*.checkpoint.h5 "$archive.runs/" || return
      echo "rebuild: $2: no run files in $dir: resuming from the checkpoints kept in $kept"
    fi
    "$top/cluster/run-campaign" "$sweep" "$archive" "$3" "${from_slim[@]}" &
    local pid=$!
    echo $pid > "$taken/$2.pid"
    wait $pid && rc=0 || rc=$?
    rm -f "$taken/$2.pid"
    return $rc
  }
  # Each lane takes the next archive of stage 2 no lane has taken, until none is left or a
  # campaign stops; then stage 1's archive (the last: stages 1a and 1, one after the other) runs
  # on all ranks. Ctrl-C or SIGTERM asks every running campaign to save and stop (exit 3: the
  # same command resumes); lanes in the background would not see Ctrl-C themselves.
  taken=$(mktemp -d)
  trap 'rm -rf "$taken"' EXIT
  stop() {
    touch "$taken/stop"
    for f in "$taken"/*.pid; do [[ -e $f ]] && kill -USR1 "$(< "$f")" 2> /dev/null; done
  }
  trap stop INT TERM USR1
  last=$(tail -n 1 <<<"$archives")
  run_archive() {  # ARCHIVE RANKS: its stages in order
    local stage
    for stage in "${stages[@]}"; do
      [[ ${stage#* } == "$1" ]] || continue
      [[ -e $taken/stop ]] && return 3
      run_stage $stage "$2" || return
    done
  }
  lane() {
    local name
    for name in $archives; do
      [[ $name != "$last" ]] && mkdir "$taken/$name" 2> /dev/null || continue
      run_archive "$name" "$((ranks / lanes))" || return
    done
  }
  await() {  # PID...: the first nonzero exit of them, once all are gone
    local pid status rc=0
    for pid in "$@"; do
      while :; do  # a trapped signal ends `wait` early: wait again until it is gone
        wait "$pid" && status=0 || status=$?
        kill -0 "$pid" 2> /dev/null || break
      done
      ((status == 0 || rc != 0)) || rc=$status
    done
    return $rc
  }
  pids=()
  for ((i = 0; i < lanes; i++)); do lane & pids+=($!); done
  rc=0
  await "${pids[@]}" || rc=$?
  if ((rc == 0)); then run_archive "$last" "$ranks" & await $! || rc=$?; fi
  ((rc == 0)) || { keep_checkpoints; exit "$rc"; }
fi
keep_checkpoints
# Each archive's slim copy (stickslip slim: no time series, which the table does not read) is
# committed, so the table can be redrawn when the campaign folder is gone; it is drawn from
# that copy only when the archive is missing.
mkdir -p "$results/archives"
sources=()
for name in $(sort <<<"$archives"); do
  archive=$dir/$name.h5 slim=$results/archives/$name.h5
  if [[ -f $archive ]]; then
    "${STICKSLIP_BIN:-$top/build/stickslip}" slim "$archive" -o "$slim" > /dev/null
    sources+=("$archive")
  elif [[ -f $slim ]]; then
    echo "rebuild: no $archive: drawn from its slim copy $slim" >&2
    sources+=("$slim")
  fi
done
((${#sources[@]})) || { echo "rebuild: no archive in $dir yet" >&2; exit 1; }
"$top/analysis/validation" "${sources[@]}" -o "$results"
# The same runs against the default instead (its own seeds' spread the floors): the settings
# that differ from it in one key alone, save points (none; every 1000 steps) and the intruder's
# spin, paired with it directly.
"$top/analysis/validation" "${sources[@]}" -o "$results/against_default" \
  --reference '{"dt": 0.001, "velocity_iterations": 5, "save_interval": 100000, "intruder_spin": "fixed"}'
exit
}
