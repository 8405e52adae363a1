#!/usr/bin/env bash
# stickslip slim and campaign --reuse on the slim copies committed in the repository (written by
# the Python slim tool that `stickslip slim` replaced) and on one `stickslip slim` writes of them:
# every committed copy gives all its done runs to a campaign of its own sweep (dry run), the
# smallest one to a real campaign that then runs nothing; a copy of a copy keeps the rises and
# says whether every job is done; a copy refuses to be written over its own archive and leaves
# one already there when its archive is no campaign's. (tests/campaign_test.sh reuses a slim
# copy of a fresh campaign.)
#   tests/slim_reuse_test.sh BUILD/stickslip
set -euo pipefail
bin=$(readlink -f "$1")
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$here")
python=/usr/bin/python3
work=$(mktemp -d /tmp/slim_reuse_test.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() {
  echo "FAIL: $*"
  exit 1
}

# The committed slim copies: every HDF5 file of the source tree with a root attribute slim_of.
find "$top" -name '*.h5' -not -path "$top/build*" -not -path '*.runs/*' -print0 \
  | xargs -0 "$python" -c '
import sys, h5py
for p in sys.argv[1:]:
    try:
        with h5py.File(p, "r") as f:
            if "slim_of" in f.attrs:
                print(p)
    except OSError:
        pass' | sort > committed.txt
(($(wc -l < committed.txt) >= 1)) || fail "no committed slim copy found under $top"

# The sweep a copy was written from, and the number of its planned jobs it holds done.
sweep_of() { "$python" -c 'import sys, h5py; print(h5py.File(sys.argv[1], "r")["campaign"].attrs["sweep_json"])' "$1"; }
done_planned() {
  "$python" -c '
import sys, h5py
f = h5py.File(sys.argv[1], "r")
planned = [j.decode() if isinstance(j, bytes) else j for j in f["campaign/jobs/job_id"][()]]
print(len(planned), sum(1 for j in planned if j in f["runs"] and f["runs"][j].attrs["status"] == "done"))' "$1"
}

n=0
while read -r copy; do
  n=$((n + 1))
  sweep_of "$copy" > "sweep$n.json"
  read -r planned done <<<"$(done_planned "$copy")"
  "$bin" campaign "sweep$n.json" -o "c$n.h5" --reuse "$copy" --dry-run > "dry$n.out" 2> "dry$n.err" \
    || fail "dry run reusing $copy: $(cat "dry$n.err")"
  grep -q "^$planned jobs, 0 stored, $done to reuse" "dry$n.out" \
    || fail "$copy: $done of $planned jobs done, but: $(tail -1 "dry$n.out")"
  [[ -e c$n.h5 || -e c$n.h5.runs ]] && fail "the dry run wrote files"
  if ((done == planned)); then
    "$bin" slim --all-done "$copy" || fail "$copy holds every job done, --all-done says not"
  fi
  "$bin" slim "$copy" -o "re$n.h5" > /dev/null || fail "stickslip slim of $copy"
done < committed.txt
echo "dry runs reuse every done run of the $n committed slim copies"

# A copy's table is built from its runs (format/slim_copy.h): each committed copy's table is what
# this build makes of its runs, every column, with the per-statistic counts. A change to how the
# table is computed that would change a committed copy fails here until the copies are re-slimmed.
"$python" - committed.txt <<'PY' || fail "a committed copy's table is not what its runs give"
import sys, h5py, numpy as np
for n, copy in enumerate(open(sys.argv[1]).read().split(), start=1):
    with h5py.File(copy, "r") as old, h5py.File(f"re{n}.h5", "r") as new:
        a, b = old["campaign/table"], new["campaign/table"]
        assert sorted(a) == sorted(b), (copy, sorted(set(a) ^ set(b)))
        assert "creep_velocity_n" in a and "force_p10_se" in a, copy
        for k in a:
            x, y = a[k][()], b[k][()]
            same = (np.array_equal(x, y, equal_nan=True) if x.dtype.kind == "f" else
                    x.shape == y.shape and all(p == q for p, q in zip(x.ravel(), y.ravel())))
            assert same, (copy, k)
        assert dict(a.attrs) == dict(b.attrs), copy
print(f"re-slimmed, every committed copy's table is the one its runs give")
PY

# The smallest committed copy whose jobs are all done: a real campaign runs none of them.
smallest=$(xargs ls -S < committed.txt | tail -1)
sweep_of "$smallest" > small.json
read -r planned done <<<"$(done_planned "$smallest")"
((planned == done)) || fail "$smallest is not wholly done"
"$bin" campaign small.json -o small.h5 --reuse "$smallest" > small.log 2>&1 || fail "campaign: $(tail -5 small.log)"
grep -qE "[^0-9]0 to run" small.log || fail "the campaign ran jobs: $(grep -E 'to run' small.log)"

# A copy of the committed copy, by stickslip slim: the same runs, rises kept, reusable alike.
"$bin" slim "$smallest" -o again.h5 > again.out || fail "stickslip slim of a slim copy"
[[ $(cat again.out) == again.h5 ]] || fail "slim does not name what it wrote: $(cat again.out)"
"$python" - "$smallest" again.h5 small.h5 <<'PY' || fail "the copy of the copy, or the reused runs"
import sys, h5py, numpy as np
old, new, reused = (h5py.File(p, "r") for p in sys.argv[1:])
assert new.attrs["slim_of"] == sys.argv[1].rsplit("/", 1)[1], new.attrs["slim_of"]
assert new.attrs["slim_dropped"] == "series, snapshots"
assert sorted(new["runs"]) == sorted(old["runs"]) and sorted(new["campaign"]) == sorted(old["campaign"])
for job_id, run in old["runs"].items():
    copy = new["runs"][job_id]
    assert dict(copy.attrs) == dict(run.attrs), job_id
    # Copied as it was; a run of a copy older than the rises, without series, has none to add.
    assert ("stick_rise" in copy) == ("stick_rise" in run), job_id
    if "stick_rise" in run:
        assert np.array_equal(copy["stick_rise"][()], run["stick_rise"][()], equal_nan=True), job_id
    for key, value in run["analysis"].attrs.items():
        assert np.array_equal(copy["analysis"].attrs[key], value, equal_nan=True), (job_id, key)
    got = reused["runs"][job_id]
    assert "series" not in got and got.attrs["series_dropped"] == sys.argv[1].rsplit("/", 1)[1], dict(got.attrs)
    assert np.array_equal(got["analysis/force_pdf"][()], run["analysis/force_pdf"][()])
PY
"$bin" campaign small.json -o small2.h5 --reuse again.h5 --dry-run | grep -q "^$planned jobs, 0 stored, $done to reuse" \
  || fail "the copy of the copy gives not every run to reuse"

# --all-done: given job ids, one more than planned is not done; an empty list is refused.
"$python" -c 'import sys, h5py; print("\n".join(j.decode() for j in h5py.File(sys.argv[1], "r")["campaign/jobs/job_id"][()]))' \
  again.h5 > ids.txt
"$bin" slim --all-done again.h5 --jobs - < ids.txt || fail "--all-done with the planned ids from stdin"
{ cat ids.txt; echo 0123456789abcdef; } > grown.txt
if "$bin" slim --all-done again.h5 --jobs grown.txt; then fail "a job never run counted done"; fi
echo > empty.txt
set +e
"$bin" slim --all-done again.h5 --jobs empty.txt 2> empty.err
rc=$?
set -e
((rc == 2)) && grep -q "lists no job id" empty.err || fail "an empty job list: exit $rc, $(cat empty.err)"
if "$bin" slim --all-done missing.h5; then fail "a missing file counted done"; fi

# Refusals: over its own archive, or from a file that is no campaign's; the copy there stays.
before=$(md5sum < again.h5)
if "$bin" slim again.h5 -o again.h5 2> self.err; then fail "a copy was written over its archive"; fi
grep -q "would replace the archive itself" self.err || fail "no reason given: $(cat self.err)"
echo "a user's notes" > notes.h5
if "$bin" slim notes.h5 -o again.h5 2> notes.err; then fail "a text file was slimmed"; fi
grep -q "notes.h5" notes.err || fail "the refusal does not name the file: $(cat notes.err)"
[[ $(md5sum < again.h5) == "$before" ]] || fail "a failed slim changed the copy already there"
ls | grep -q '\.tmp\.' && fail "a temporary file was left: $(ls)"
echo "slim_reuse: passed"
