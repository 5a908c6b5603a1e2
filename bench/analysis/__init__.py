"""Turning a run's tidy results into claims and tables: re-acquisition and generalisation
statistics, Table III, baseline strength, run-to-run comparison. Imports from `bench.run` (its
readers and configs) and the shared modules, nothing from `bench.report` or above."""
