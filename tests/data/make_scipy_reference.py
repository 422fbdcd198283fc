#!/usr/bin/python3
"""Writes tests/data/scipy_reference.txt: random curves and what scipy says of them.

Run by hand with a Python that has scipy (Debian: /usr/bin/python3 with python3-scipy):
    /usr/bin/python3 tests/data/make_scipy_reference.py > tests/data/scipy_reference.txt
tests/scipy_reference_test.cpp rebuilds every curve with crspline and compares positions
and derivatives 1 to 3 at the listed parameters. The file is data from an independent
implementation (scipy's CubicSpline, PchipInterpolator, Akima1DInterpolator and
CubicHermiteSpline), never output of crspline.

Each case is one line of whitespace-separated tokens:
    rule end dim n  knots...  points (n * dim)...  [extra...]  q  params (q)...  values...
rule: cubic_spline | pchip | akima | hermite; end: natural, not-a-knot, clamped, periodic,
given (extra: start and end derivative, dim each) or - ; hermite's extra is its n * dim
tangents. A periodic spline has n + 1 knots (the closing one; scipy's y repeats point 0).
values: for each parameter, orders 0 to 3, dim numbers each.
"""
import sys

import numpy as np
import scipy
from scipy.interpolate import (Akima1DInterpolator, CubicHermiteSpline, CubicSpline,
                               PchipInterpolator)

rng = np.random.default_rng(20261214)


def knots_for(n):
    steps = rng.uniform(0.05, 3.0, n - 1)
    if rng.random() < 0.3:  # some uneven spacing
        steps *= rng.choice([0.01, 1.0, 10.0], n - 1)
    return np.concatenate([[rng.uniform(-5, 5)], steps]).cumsum()


def points_for(n, dim):
    kind = rng.random()
    if kind < 0.2:  # holds and steps, where the monotone rules matter
        p = rng.choice([0.0, 1.0, 2.5], (n, dim))
    elif kind < 0.4:  # monotone data
        p = rng.uniform(0, 2, (n, dim)).cumsum(axis=0)
    else:
        p = rng.normal(0, 3, (n, dim)).cumsum(axis=0)
    return p


def fmt(values):
    return " ".join(repr(float(v)) for v in np.ravel(values))


def emit(rule, end, x, p, extra, f, t0, t1):
    q = np.concatenate([rng.uniform(t0, t1, 6), x[: min(len(x), 4)], [t0, t1]])
    values = []
    for u in q:
        for order in range(4):
            values.append(np.atleast_1d(f(u, order)))
    line = [rule, end, str(p.shape[1]), str(p.shape[0]), fmt(x), fmt(p)]
    if extra is not None:
        line.append(fmt(extra))
    line += [str(len(q)), fmt(q), fmt(np.array(values))]
    print(" ".join(line))


print(f"# scipy {scipy.__version__}, numpy {np.__version__}: see make_scipy_reference.py")
for case in range(240):
    dim = 1 + case // 5 % 3
    n = int(rng.choice([2, 3, 4, 5, 7, 12, 30]))
    x = knots_for(n)
    p = points_for(n, dim)
    rule = ["cubic_spline", "cubic_spline", "pchip", "akima", "hermite"][case % 5]
    if rule == "cubic_spline":
        end = ["natural", "not-a-knot", "clamped", "periodic", "given"][case // 5 % 5]
        extra = None
        if end == "periodic":
            if n < 3:
                n, x, p = 3, knots_for(3), points_for(3, dim)
            xs = np.concatenate([x, [x[-1] + rng.uniform(0.1, 3.0)]])
            f = CubicSpline(xs, np.vstack([p, p[:1]]), bc_type="periodic")
            emit(rule, end, xs, p, None, lambda u, k: f(u, k), xs[0], xs[-1])
            continue
        if end == "given":
            extra = rng.normal(0, 2, (2, dim))
            bc = ((1, extra[0]), (1, extra[1]))
        else:
            bc = end
        f = CubicSpline(x, p, bc_type=bc)
    elif rule == "pchip":
        end, extra = "-", None
        f = PchipInterpolator(x, p)
    elif rule == "akima":
        if n < 3:
            n = 3
            x, p = knots_for(3), points_for(3, dim)
        end, extra = "-", None
        f = Akima1DInterpolator(x, p)
    else:
        end = "-"
        extra = rng.normal(0, 2, (n, dim))
        f = CubicHermiteSpline(x, p, extra)
    emit(rule, end, x, p, extra, lambda u, k: f(u, k), x[0], x[-1])
