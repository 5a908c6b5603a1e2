"""Running a matrix: typed configs, the dataset stage, cells, executors, the runner and the other
stages that compute (reference maps, latency, engine checks). Imports nothing from
`bench.analysis`, `bench.report`, `bench.workflows` or `bench.cli`."""
