"""Occupancy-grid mapping and map comparison."""
