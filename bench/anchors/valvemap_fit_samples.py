#!/usr/bin/python3
"""scipy anchor of `valvemap fit REC --samples` (the modified orifice equation, thesis eq 3.8).

The same residual (relative: Q_model / Q_measured - 1), the same scaling (x, dP, Q by their
largest values; exponents in units of 1/x_max), Levenberg-Marquardt (scipy.optimize.least_squares
method "lm", MINPACK) with the analytic Jacobian, from the thesis start S0 (Sec. 3.2.3) with the
linear coefficients solved by least squares first. Timed as a whole process by scripts/bench,
Python start-up and numpy.loadtxt included.
  /usr/bin/python3 bench/anchors/valvemap_fit_samples.py REC.csv
"""
import sys

import numpy as np
from scipy.optimize import least_squares

data = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
x, dp, q = data[:, 0] * 1e-3, data[:, 1] * 1e6, data[:, 2] / 60000.0  # mm, MPa, L/min -> SI
xs, ps, qs = x.max(), dp.max(), q.max()
xi, pi, qt = x / xs, dp / ps, q / qs
u = xi * np.sqrt(pi) / qt  # the residual is (b1 + b2 e3) pi u + (b4 + b5 e6) u - 1


def residuals(p):
    b1, b2, a3, b4, b5, a6 = p
    return ((b1 + b2 * np.exp(a3 * xi)) * pi + b4 + b5 * np.exp(a6 * xi)) * u - 1.0


def jacobian(p):
    b1, b2, a3, b4, b5, a6 = p
    e3, e6 = np.exp(a3 * xi), np.exp(a6 * xi)
    return np.column_stack([pi * u, pi * e3 * u, b2 * xi * pi * e3 * u, u, e6 * u, b5 * xi * e6 * u])


a3, a6 = -10000.0 * xs, -10000.0 * xs  # thesis S0, scaled
e3, e6 = np.exp(a3 * xi), np.exp(a6 * xi)
linear = np.linalg.lstsq(np.column_stack([pi * u, pi * e3 * u, u, e6 * u]), np.ones_like(u), rcond=None)[0]
start = [linear[0], linear[1], a3, linear[2], linear[3], a6]
fit = least_squares(residuals, start, jac=jacobian, method="lm", xtol=1e-12, ftol=1e-12)
b1, b2, a3, b4, b5, a6 = fit.x
slope, intercept = ps ** 1.5 * xs / qs, ps ** 0.5 * xs / qs
c = [b1 / slope, b2 / slope, a3 / xs, b4 / intercept, b5 / intercept, a6 / xs]
print("C1..C6 " + " ".join(f"{v:.6e}" for v in c) + f", cost {np.sum(fit.fun ** 2):.6g}, {fit.nfev} evaluations")
