#!/usr/bin/python3
"""Writes tests/data/smoothing_reference.txt: noisy data and scipy's smoothing splines of it.

Run by hand with a Python that has scipy 1.10 (Debian: /usr/bin/python3 with python3-scipy):
    /usr/bin/python3 tests/data/make_smoothing_reference.py > tests/data/smoothing_reference.txt
tests/fit_test.cpp smooths every case with crspline and compares values and derivatives 1
and 2 with scipy's make_smoothing_spline at the given lambda, and the GCV score of the lambda
crspline chooses with that of the lambda scipy chooses (scored by the test's own formula).
The file is output of scipy, never of crspline.

Each case is one line of whitespace-separated tokens:
    dim n weighted lambda  x (n)  y (n * dim)  w (n)  q  params (q)  values  gcv_lambdas (dim)
values: for each parameter, orders 0 to 2, dim numbers each, at the given lambda;
gcv_lambdas: the lambda scipy's GCV search chooses for each component (its weights, if any).
The abscissas are jittered grids (the well-conditioned data the comparison is for).
"""
import numpy as np
import scipy
import scipy.interpolate._bsplines as bsplines
from scipy.interpolate import make_smoothing_spline

rng = np.random.default_rng(20261218)
chosen = []
search = bsplines._compute_optimal_gcv_parameter


def recording(*args):
    lam = search(*args)
    chosen.append(lam)
    return lam


bsplines._compute_optimal_gcv_parameter = recording


def fmt(values):
    return " ".join(repr(float(v)) for v in np.ravel(values))


print(f"# scipy {scipy.__version__}, numpy {np.__version__}: see make_smoothing_reference.py")
for n, dim, weighted in [(5, 1, False), (6, 2, True), (20, 1, False), (40, 3, True),
                         (100, 2, False), (150, 1, True), (300, 3, False), (400, 1, True)]:
    span = rng.uniform(1, 20)
    h = span / (n - 1)
    x = rng.uniform(-5, 5) + h * (np.arange(n) + rng.uniform(-0.3, 0.3, n))
    u = (x - x[0]) / span
    y = np.stack([rng.uniform(0.5, 5) * np.sin(rng.uniform(2, 9) * u + rng.uniform(0, 6))
                  + rng.normal(0, rng.uniform(0.01, 0.5), n) for _ in range(dim)], axis=1)
    w = rng.uniform(0.2, 3, n) if weighted else np.ones(n)
    lam = h ** 3 * 10 ** rng.uniform(-1, 3)
    q = np.concatenate([rng.uniform(x[0], x[-1], 8), x[:3], [x[-1]]])
    values = []
    splines = [make_smoothing_spline(x, y[:, c], w if weighted else None, lam)
               for c in range(dim)]
    for t in q:
        for order in range(3):
            values.append([s(t, order) for s in splines])
    chosen.clear()
    for c in range(dim):
        make_smoothing_spline(x, y[:, c], w if weighted else None)
    print(dim, n, int(weighted), repr(lam), fmt(x), fmt(y), fmt(w), len(q), fmt(q),
          fmt(np.array(values)), fmt(chosen))
