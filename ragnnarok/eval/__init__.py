"""Evaluation: point-cloud quality (the paper's Table II) and GNN classification metrics."""
