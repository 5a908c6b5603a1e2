"""Compiled selection: the k-th smallest of an array in linear time (quickselect), shared by the
front end's graph kernel and the back ends' ICP trimming (a leaf module: numpy and numba only)."""

from __future__ import annotations

from numba import njit

from ragnnarok.numba_cache import configure

configure()  # numba's cache folder named by the compiled sources: an edited callee is never served stale


@njit(cache=True)
def kth_smallest(a, k):
    """The ``k``-th smallest (0-based) of the 1-D array ``a``, which is reordered (Hoare quickselect;
    the same value as ``np.partition(a, k)[k]``)."""
    lo, hi = 0, a.shape[0] - 1
    while lo < hi:
        pivot = a[(lo + hi) // 2]
        i, j = lo, hi
        while i <= j:
            while a[i] < pivot:
                i += 1
            while a[j] > pivot:
                j -= 1
            if i <= j:
                a[i], a[j] = a[j], a[i]
                i += 1
                j -= 1
        if k <= j:
            hi = j
        elif k >= i:
            lo = i
        else:
            break
    return a[k]
