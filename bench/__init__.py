"""Benchmark matrices, the runner and reports; the command line.

The top layer: it depends on `ragnnarok` (data, simulator, front ends) and `localizers`
(back ends); nothing depends on it. Data flows one way through its modules:

- `config`: typed matrix configs (pydantic) loaded from YAML and expanded into variants;
- `datasets`: the dataset stage (simulate, convert, digest) -> `SequenceRef`s;
- `cache`: content-addressed storage of stage outputs;
- `cells`: the worker side: one task = a sequence x a front-end variant x its back ends;
- `executors`: local processes or Ray;
- `runner`: the orchestrator (plan, run, tidy tables);
- `report`, `table3`, `maps_eval`, `latency`: tables, figures and `report.md`;
- `maps`: reference maps per simulator environment;
- `cli`: the `ragnnarok` typer app (parses and calls only).
"""
