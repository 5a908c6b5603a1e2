"""`report.md` and its sections, written from a run's results and the analysis of them
(`bench.report.write.write_report`). Imports nothing from `bench.workflows` or `bench.cli`."""
