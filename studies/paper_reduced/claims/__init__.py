"""The paper's claims checked on the reduced sweeps' archives (studies/paper_reduced/measure_claims)."""
