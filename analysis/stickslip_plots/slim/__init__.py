"""A campaign archive without its time series and snapshots, small enough to commit."""
