"""Opening a stickslip file, and refusing clearly one written before what a reader needs."""

import os
import shutil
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


def stickslip_binary():
    """The C++ executable: STICKSLIP_BINARY, else the one installed beside this package
    (P/bin/stickslip for P/share/stickslip/analysis), the source tree's build/stickslip, or
    stickslip on PATH."""
    if os.environ.get("STICKSLIP_BINARY"):
        return os.environ["STICKSLIP_BINARY"]
    package = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    for candidate in (os.path.join(package, "..", "..", "..", "bin", "stickslip"),
                      os.path.join(package, "..", "build", "stickslip")):
        if os.access(candidate, os.X_OK):
            return os.path.normpath(candidate)
    return shutil.which("stickslip")


def check_whole(path):
    """ArchiveError unless HDF5 reads every attribute and dataset of the file within the limit.
    A damaged block can make HDF5 itself crash or loop forever (a zeroed global heap, where
    variable-length strings live), so the C++ checker (`stickslip check`, one child process
    killed past STICKSLIP_CHECK_SECONDS and 1 s per 5 MB) reads it."""
    binary = stickslip_binary()
    if binary is None:
        raise ArchiveError(f"cannot check {path} whole: no stickslip executable found (build it, install it "
                           "beside this package, or name it in STICKSLIP_BINARY)")
    try:
        child = subprocess.run([binary, "check", "--", path], capture_output=True, text=True)
    except OSError as error:
        raise ArchiveError(f"cannot check {path} whole: {binary}: {error}") from None
    if child.returncode == 0:
        sys.stderr.write(child.stderr)  # a warning: a bad STICKSLIP_CHECK_SECONDS, named
        return
    lines = child.stderr.strip().splitlines()
    reason = lines[-1] if lines else f"{binary} check: exit {child.returncode}"
    # The checker's log line: "<time> rank 0 stickslip check: <what>".
    raise ArchiveError(reason.split("stickslip check: ", 1)[-1])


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
