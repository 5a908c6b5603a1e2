"""Commands that chain the rooms: evaluations that run a small matrix and report on it, map
evaluations. The command line calls these."""
