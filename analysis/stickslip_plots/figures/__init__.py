"""The paper's Figs. 3-10 from a run file or a campaign archive (Carlevaro et al. 2020)."""

from ..plotting import notes_of

note = notes_of("figures")
