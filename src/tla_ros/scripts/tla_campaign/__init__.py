"""The campaign runner's parts (scripts/campaign): the spec, a run's directory, the local and
Slurm backends, the graph spot-check and the report."""
