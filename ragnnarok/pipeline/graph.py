"""Radius graphs over node positions, written in numpy (torch-cluster is not installable here).

``edge_index`` follows PyG (``flow='source_to_target'``): ``edge_index[0]`` are the
neighbours ``j`` and ``edge_index[1]`` the centre nodes ``i``; no self loops.

Modes:
- ``"full"``: every pair within ``radius`` (in a +/-5 m grid this is nearly complete).
- ``"knn"``: for each centre node, the ``max_neighbors`` nearest nodes within ``radius``
  (ties broken by node order, deterministic). PyG's ``radius_graph`` keeps
  ``max_num_neighbors=32`` in torch-cluster's k-d-tree traversal order, which cannot be
  reproduced without torch-cluster; nearest-32 is the documented stand-in.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

GRAPH_MODES = ("knn", "full")


def neighbor_matrix(pos: NDArray[np.floating], radius: float = 10.0, mode: str = "knn",
                    max_neighbors: int = 32) -> NDArray[np.bool_]:
    """``A[i, j]`` true when ``j`` is a neighbour of centre ``i``."""
    if mode not in GRAPH_MODES:
        raise ValueError(f"graph mode must be one of {GRAPH_MODES}, not {mode!r}")
    p = np.asarray(pos, dtype=np.float64)[:, :2]
    n = len(p)
    if n == 0:
        return np.zeros((0, 0), bool)
    d2 = (p[:, None, 0] - p[None, :, 0]) ** 2 + (p[:, None, 1] - p[None, :, 1]) ** 2
    np.fill_diagonal(d2, np.inf)
    within = d2 <= radius * radius
    if mode == "full" or n - 1 <= max_neighbors:
        return within
    k = max_neighbors
    # nearest k with ties broken by node index: a tie-break far below any real distance gap
    # makes every key of a row unique, so "key <= k-th smallest key" selects exactly k
    key = np.where(within, d2, np.inf) + np.arange(n)[None, :] * 1e-12
    kth = np.partition(key, k - 1, axis=1)[:, k - 1:k]
    return (key <= kth) & within


def edge_index_from_matrix(A: NDArray[np.bool_]) -> NDArray[np.int64]:
    """``(2, E)`` edge index ``[source j, target i]`` from a neighbour matrix."""
    i, j = np.nonzero(A)
    return np.stack([j, i]).astype(np.int64)


def radius_graph(pos: NDArray[np.floating], radius: float = 10.0, mode: str = "knn",
                 max_neighbors: int = 32) -> NDArray[np.int64]:
    return edge_index_from_matrix(neighbor_matrix(pos, radius, mode, max_neighbors))
