"""RaGNNarok pipeline stages as pure functions and small stateful components (no I/O).

Data flows: radar detections (radar frames) -> :mod:`preprocess` (merge into base,
near-range removal, static/dynamic split) -> :mod:`grid` (20-frame probabilistic
occupancy grid aligned by dead-reckoned odometry) -> :mod:`graph` (radius graph)
-> GNN (:mod:`ragnnarok.models.gnn`) -> :mod:`history` (10-frame detection history).
"""
