"""A randomised end-to-end benchmark: seeded episodes (episodes.py), run on Dask (runner.py),
summarised with confidence intervals (summary.py). `dgg-drake benchmark` is its command."""
