"""studies/paper_reduced/slip_ringdown.py prints the ring-downs C++ stored (analysis/slip_ringdown.h),
computing none: its runs have no series to compute them from."""

import importlib.util
import os

import numpy as np

from conftest import ROOT
from stickslip_fixtures import dataset, job, job_id_of, new_file, write_run

SCRIPT = os.path.join(ROOT, "studies", "paper_reduced", "slip_ringdown.py")
SUMMARY = dict(ringdown_q1=1.25, ringdown_median=2.5, ringdown_q3=4.0, ringdown_gap_q1=10.0,
               ringdown_gap_median=20.0, ringdown_gap_q3=30.0, ringdown_peak_energy_median=0.123,
               ringdown_near_drive_share=0.375)


def table_of(path, capsys):
    spec = importlib.util.spec_from_file_location("slip_ringdown", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.main(str(path))
    return capsys.readouterr().out


def test_the_table_is_the_stored_ringdowns_and_names_the_runs_without(tmp_path, capsys):
    stored, gapless, older = job(mu_d_pb=0.25, seed=1), job(mu_d_pb=0.25, seed=2), job(mu_d_pb=0.25, seed=3)
    path = tmp_path / "runs.h5"
    with new_file(path) as h5:
        for j, summary in ((stored, SUMMARY), (gapless, {k: np.nan for k in SUMMARY}), (older, {})):
            write_run(h5, j, analysis=dict(n_sticks=3, **summary))
        for j, gaps in ((stored, 3), (gapless, 0)):
            a = h5["runs"][job_id_of(j)]["analysis"]
            for name in ("ringdown_time", "ringdown_gap", "ringdown_peak_energy", "ringdown_near_drive"):
                dataset(a, name, np.ones(gaps), "1")
    lines = table_of(path, capsys).splitlines()
    assert lines[2] == (f"| 0.7724 | 0.25 | 1 | 1 | 3 | 2.5 [1.2, 4.0] | 20.0 [10.0, 30.0] | 0.123 | 0.38 | 4.0 "
                        f"| {job_id_of(stored)[:8]} |")
    assert lines[3] == f"| 0.7724 | 0.25 | 1 | 2 | 0 | - | - | - | - | 4.0 | {job_id_of(gapless)[:8]} |"
    assert f"not in the table: 1 run(s), {job_id_of(older)}." in lines[-1]
