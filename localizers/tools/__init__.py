"""File I/O of the back ends: TUM trajectories, ROS map_server maps."""
