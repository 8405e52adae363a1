"""What the Python test scripts share: their work folder, writing a dataset the archive's way,
counting checks, and telling a real PNG from an empty or broken file."""

import contextlib
import os
import shutil
import sys
import tempfile

import numpy as np

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@contextlib.contextmanager
def work_folder(prefix):
    """The folder a script writes into: --keep DIR's, left in place, else a temporary one."""
    if "--keep" in sys.argv:
        keep = sys.argv[sys.argv.index("--keep") + 1]
        os.makedirs(keep, exist_ok=True)
        yield keep
        return
    work = tempfile.mkdtemp(prefix=prefix)
    try:
        yield work
    finally:
        shutil.rmtree(work, ignore_errors=True)


def dataset(group, name, data, unit, dtype=None):
    ds = group.create_dataset(name, data=np.asarray(data, dtype=dtype))
    ds.attrs["unit"] = unit
    return ds


class Results:
    def __init__(self):
        self.passed, self.failed = 0, 0

    def check(self, condition, what):
        if condition:
            self.passed += 1
            print(f"  ok    {what}")
        else:
            self.failed += 1
            print(f"  FAIL  {what}")


def png_ok(path):
    if not os.path.isfile(path) or os.path.getsize(path) < 1000:
        return False
    with open(path, "rb") as f:
        head = f.read(24)
    width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    return head[:8] == PNG_MAGIC and head[12:16] == b"IHDR" and width > 100 and height > 100
