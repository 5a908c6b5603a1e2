"""Benchmark matrices, the runner and reports; the command line.

The top layer of the project: it depends on `ragnnarok` (data, simulator, front ends) and
`localizers` (back ends); nothing depends on it. Its modules sit in rooms that import one way,
each only from the rooms below it:

- shared, at the bottom: `records` (the cell records every room reads), `cache` (content-addressed
  stage outputs), `presets`, `palette` (one colour per front end), and the two computations that run
  inside cells, `scoring` and `reference_map` (they stay here because their module names are part
  of every cell's and map's cache key; decision 0029);
- `run`: matrix configs, the dataset stage, cells, executors, the runner (plan, run, tidy tables),
  reference maps, latency and engine measurements;
- `analysis`: tidy results -> claims and tables (re-acquisition, generalisation, Table III,
  baseline strength, comparisons between runs);
- `report`: `report.md` and its sections from a run's results;
- `workflows`: commands that chain the rooms (evaluations that run a matrix and report on it);
- `cli`: the `ragnnarok` typer app (parses and calls only).
"""
