"""Opening a stickslip file, and refusing clearly one written before what a reader needs."""

import time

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


def open_file(path, wait_seconds=WAIT_FOR_WRITER_SECONDS):
    """The file opened read-only, or ArchiveError naming the path and HDF5's complaint."""
    deadline = time.monotonic() + wait_seconds
    while True:
        try:
            return h5py.File(path, "r")
        except (OSError, ValueError) as error:
            if "unable to lock file" in str(error) and time.monotonic() < deadline:
                time.sleep(0.05)
                continue
            raise ArchiveError(f"cannot open {path}: {error}") from None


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
