"""Pure maths of the back ends: trajectories and trajectory metrics (no I/O)."""
