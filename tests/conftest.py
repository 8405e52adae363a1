"""pytest set-up for the Python tests: the package beside the launchers is importable, the
fixture writers beside this file too, and the markers the ctest entries select on."""

import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "analysis"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def pytest_configure(config):
    config.addinivalue_line("markers", "integration: runs a launcher or the binary end to end")


def launcher(name):
    return os.path.join(ROOT, "analysis", name)


def stickslip_binary():
    """The C++ executable under test (ctest sets STICKSLIP_BINARY), else the source tree's build."""
    return os.environ.get("STICKSLIP_BINARY", os.path.join(ROOT, "build", "stickslip"))


def run(command, env=None):
    """A command as a user runs it: its exit code, stdout and stderr, as text."""
    return subprocess.run(command, capture_output=True, text=True, timeout=900, env=env)


@pytest.fixture
def bad_python_env(tmp_path):
    """An environment whose first python3 on PATH has no h5py (like a pyenv shim)."""
    bin_dir = tmp_path / "bad_python_bin"
    bin_dir.mkdir()
    fake = bin_dir / "python3"
    fake.write_text("#!/bin/sh\necho 'ModuleNotFoundError: No module named h5py' >&2\nexit 1\n")
    fake.chmod(0o755)
    return dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}")
