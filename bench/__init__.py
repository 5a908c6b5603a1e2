"""Benchmark matrices, the runner and reports. Not built yet: see issue 6."""
