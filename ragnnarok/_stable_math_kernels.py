"""The compiled kernels of :mod:`ragnnarok.stable_math` (imported on its first use): numpy ufuncs
over float64 whose element kernel is the C library's scalar function of the same name."""

from __future__ import annotations

import math

import numba

from ragnnarok.numba_cache import configure

configure()


@numba.vectorize(["float64(float64)"], cache=True)
def _sin(x):
    return math.sin(x)


@numba.vectorize(["float64(float64)"], cache=True)
def _cos(x):
    return math.cos(x)


@numba.vectorize(["float64(float64)"], cache=True)
def _tan(x):
    return math.tan(x)


@numba.vectorize(["float64(float64)"], cache=True)
def _arcsin(x):
    return math.asin(x)


@numba.vectorize(["float64(float64)"], cache=True)
def _arccos(x):
    return math.acos(x)


@numba.vectorize(["float64(float64)"], cache=True)
def _arctan(x):
    return math.atan(x)


@numba.vectorize(["float64(float64, float64)"], cache=True)
def _arctan2(x, y):
    return math.atan2(x, y)


@numba.vectorize(["float64(float64)"], cache=True)
def _exp(x):
    return math.exp(x)


@numba.vectorize(["float64(float64)"], cache=True)
def _log(x):
    return math.log(x)


@numba.vectorize(["float64(float64)"], cache=True)
def _log10(x):
    return math.log10(x)


@numba.vectorize(["float64(float64, float64)"], cache=True)
def _power(x, y):
    return math.pow(x, y)


# the numpy ufuncs themselves: a DUFunc's call adds about 1.5 us of Python per call
sin = _sin.ufunc
cos = _cos.ufunc
tan = _tan.ufunc
arcsin = _arcsin.ufunc
arccos = _arccos.ufunc
arctan = _arctan.ufunc
arctan2 = _arctan2.ufunc
exp = _exp.ufunc
log = _log.ufunc
log10 = _log10.ufunc
power = _power.ufunc
