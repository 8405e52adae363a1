"""The paper's claims checked on the reduced sweeps' archives (analysis/claims)."""
