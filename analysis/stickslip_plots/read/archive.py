"""Opening a stickslip file, and refusing clearly one written before what a reader needs."""

import math
import os
import subprocess
import sys
from time import monotonic, sleep

import h5py


class ArchiveError(Exception):
    """A file a reader cannot use; the message says why and what to do."""


# Readers take the constants, planned jobs, points and reason codes from the file. A file written
# before the C++ side stored them is refused, never read with Python copies of C++ defaults.
REGENERATE = ("the file was written by a stickslip older than this reader. Regenerate it with "
              "the current stickslip: `stickslip analyze FILE` rewrites a file's analysis, or "
              "run the job or campaign again")


# A running campaign's master holds the archive for writing while it copies a run in (well under
# a second); HDF5's file lock then refuses readers, who wait it out rather than fail.
WAIT_FOR_WRITER_SECONDS = 30.0


# The versions of the file layout this reader understands (campaign/format/layout.json; a test
# holds the two equal). A file of another is refused, never misread.
READABLE_FORMAT_VERSIONS = (1,)


def require_known_format(h5, path):
    """ArchiveError naming the file, the format_version it has and the versions read here."""
    understood = ", ".join(str(v) for v in READABLE_FORMAT_VERSIONS)
    advice = (f"; this stickslip reads format_version {understood} (campaign/format/layout.json): "
              "read it with the stickslip that wrote it")
    if "format_version" not in h5.attrs:
        raise ArchiveError(f"{path} has no format_version{advice}")
    found = h5.attrs["format_version"]
    if not (getattr(found, "shape", ()) == () and str(found).lstrip("-").isdigit()
            and int(found) in READABLE_FORMAT_VERSIONS):
        raise ArchiveError(f"{path} has format_version {found}{advice}")


# A damaged block can make HDF5 itself loop forever (a zeroed global heap, where variable-length
# strings live), so a file is first read whole by a child process that is killed past a limit:
# 20 s (STICKSLIP_CHECK_SECONDS) and 1 s per 5 MB, as the C++ tools' checker
# (campaign/store/h5_check_process.cpp).
def check_seconds():
    text = os.environ.get("STICKSLIP_CHECK_SECONDS")
    if text is None:
        return 20.0
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (0.0 < value < math.inf):
        print(f"stickslip: STICKSLIP_CHECK_SECONDS={text} is no positive number of seconds: 20 used",
              file=sys.stderr)
        return 20.0
    return value


CHECK_SECONDS = check_seconds()
_READ_WHOLE = """
import sys, h5py
def read(name, obj):
    for key in obj.attrs:
        obj.attrs[key]
    if isinstance(obj, h5py.Dataset):
        obj[()]
with h5py.File(sys.argv[1], "r") as h5:
    read("/", h5)
    h5.visititems(read)
"""


def check_whole(path):
    """ArchiveError unless HDF5 reads every attribute and dataset of the file within the limit."""
    limit = CHECK_SECONDS + os.path.getsize(path) / 5e6
    damaged = f"{path} is damaged: HDF5 cannot read it whole"
    try:
        child = subprocess.run([sys.executable, "-c", _READ_WHOLE, path], capture_output=True,
                               text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        raise ArchiveError(f"{damaged} (it stalled for {limit:.0f} s)") from None
    if child.returncode != 0:
        lines = child.stderr.strip().splitlines()
        raise ArchiveError(f"{damaged} ({lines[-1] if lines else f'exit {child.returncode}'})")


def open_file(path, wait_seconds=WAIT_FOR_WRITER_SECONDS):
    """The file opened read-only, checked whole and of a known format, or ArchiveError naming
    the path and why.
    It is held open during the check, so that a campaign's master cannot write meanwhile."""
    deadline = monotonic() + wait_seconds
    while True:
        try:
            h5 = h5py.File(path, "r")
            break
        except (OSError, ValueError) as error:
            if "unable to lock file" in str(error) and monotonic() < deadline:
                sleep(0.05)
                continue
            raise ArchiveError(f"cannot open {path}: {error}") from None
    try:
        check_whole(path)
        require_known_format(h5, path)
    except ArchiveError:
        h5.close()
        raise
    return h5


def require(h5, names, what="file"):
    """ArchiveError naming every one of `names` (paths in h5) that is missing."""
    missing = []
    for name in names:
        parts = name.split("/")
        # The outermost missing group or dataset: "/campaign/jobs" rather than each of its sets.
        first = next(("/".join(parts[:i]) for i in range(1, len(parts) + 1)
                      if "/".join(parts[:i]) not in h5), None)
        if first is not None and "/" + first not in missing:
            missing.append("/" + first)
    if missing:
        raise ArchiveError(f"{h5.filename} ({what}) has no {', '.join(missing)}: {REGENERATE}")


def is_campaign(h5):
    """A campaign archive (/campaign: planned jobs and the per-point table); else a run file."""
    return "campaign" in h5
