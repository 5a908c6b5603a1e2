"""Models: the RaGNNarok GNN (and, later, the RadarHD and RadCloud baselines)."""
