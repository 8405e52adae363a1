"""The run groups of a file that still hold their time series: a run taken from a slim copy
(series_dropped) has none, and the scripts that read series say which they left out."""

import json


def runs_with_series(h5):
    """([(group, job)] of the runs with a series, [job ids of those without])."""
    kept, without = [], []
    for group in h5["runs"].values():
        if "series" in group:
            kept.append((group, json.loads(group.attrs["job_json"])))
        else:
            without.append(group.name.split("/")[-1])
    return kept, without


def without_series_note(job_ids):
    """The footnote under a table drawn from series, naming the runs left out."""
    return (f"\nWithout their time series (taken from a slim copy), so not in the table: "
            f"{len(job_ids)} run(s), {', '.join(sorted(job_ids))}. The table drawn while their "
            "series existed is in this file's git history.")
