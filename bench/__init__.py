"""The command line (`bench.cli`), and later benchmark matrices, the runner and reports (issue 6).

The top layer: it depends on `ragnnarok` (data, simulator, front ends) and `localizers` (back ends).
"""
