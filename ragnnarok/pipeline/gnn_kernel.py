"""Compiled (numba) GNN of :class:`ragnnarok.models.gnn.DenseGNN` on neighbour lists.

Float32 like the reference; numba's products go through scipy's BLAS, not numpy's, so the scores
agree with the numpy path to about 1e-7, not bit for bit (tested: ``tests/test_pipeline_kernels.py``).
``start (N + 1,)``/``nbr``: centre ``i``'s neighbours ``nbr[start[i]:start[i + 1]]``
(:func:`ragnnarok.pipeline.kernels.neighbours_kernel`); weights as ``DenseGNN.layers``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ragnnarok.numba_cache import configure

configure()  # numba's cache folder named by the compiled sources: an edited callee is never served stale


@njit(cache=True)
def gnn_kernel(x, start, nbr, Wl1, bl1, Wr1, Wl2, bl2, Wr2, Wl3, bl3, Wr3):
    """:class:`ragnnarok.models.gnn.DenseGNN` from neighbour lists: ``x (N, 4)`` -> ``p_valid (N,)``.

    The row-normalised adjacency is built as the reference builds it (``1 / deg`` in float32) and
    the products run through BLAS, which beats compiled loops at these sizes. The last layer
    aggregates after its one-column product (``M (h W_l)``, not ``(M h) W_l``: the same value, 16
    times fewer operations on the adjacency)."""
    n = x.shape[0]
    M = np.zeros((n, n), np.float32)
    for i in range(n):
        inv = np.float32(1.0) / np.float32(max(start[i + 1] - start[i], 1))
        for e in range(start[i], start[i + 1]):
            M[i, nbr[e]] = inv
    h = np.ascontiguousarray(x)
    h = np.maximum(np.dot(np.dot(M, h), Wl1) + bl1 + np.dot(h, Wr1), np.float32(0.0))
    h = np.maximum(np.dot(np.dot(M, h), Wl2) + bl2 + np.dot(h, Wr2), np.float32(0.0))
    z = (np.dot(M, np.dot(h, Wl3)) + bl3 + np.dot(h, Wr3))[:, 0]
    return np.float32(1.0) / (np.float32(1.0) + np.exp(-z))
