"""The paper's Fig. 1 (the pack, the intruder, the spring and its driven end) and a movie of one
stick-slip cycle, from a run's grain snapshots."""

from ..plotting import notes_of

note = notes_of("movie")
