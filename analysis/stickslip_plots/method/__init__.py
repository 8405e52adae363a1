"""Speed against accuracy of the simulation method, from a method campaign's archive."""

from ..plotting import notes_of

note = notes_of("method_chart")
