#!/usr/bin/python3
"""scipy anchor of `sysid fit REC --input v --output x --model p1d --split 0.5`.

The same model (first-order lag plus dead time, gain, output offset; exact zero-order-hold
discretisation with the dead time split across the hold interval, starting at rest at the first
input), the same estimation half, fitted by scipy.optimize.least_squares (trust-region
reflective, bounds, 2-point Jacobian) from a grid start like the toolkit's. Timed as a whole
process by scripts/bench, Python start-up and numpy.genfromtxt included.
  /usr/bin/python3 bench/anchors/sysid_fit_p1d.py REC.csv
"""
import sys

import numpy as np
from scipy.optimize import least_squares
from scipy.signal import lfilter

data = np.genfromtxt(sys.argv[1], delimiter=",", skip_header=1)
t, u, y = data[:, 0], data[:, 1], data[:, 2] * 1e-3  # x in mm -> m
ts = t[1] - t[0]
n = len(u) // 2
u, y = u[:n], y[:n]


def simulate(tau, delay):
    """Unit-gain response: x[k+1] = a x[k] + g_late u[k-d] + g_early u[k-d-1]."""
    d = int(np.floor(delay / ts))
    f = delay / ts - d
    a = np.exp(-ts / tau)
    late = 1.0 - np.exp(-(1.0 - f) * ts / tau)
    early = np.exp(-(1.0 - f) * ts / tau) * (1.0 - np.exp(-f * ts / tau))
    padded = np.concatenate([np.full(d + 1, u[0]), u])
    v = late * padded[1:n + 1] + early * padded[:n]
    x, _ = lfilter([0.0, 1.0], [1.0, -a], v, zi=[u[0]])  # x[0] = u[0]: at rest
    return x


def residuals(p):
    gain, tau, delay, offset = p
    return gain * simulate(tau, delay) + offset - y


best = None
for tau in np.geomspace(ts / 2, n * ts / 2, 24):
    for delay in np.linspace(0.0, 20 * ts, 11):
        s = simulate(tau, delay)
        design = np.column_stack([s, np.ones(n)])
        coef, cost, *_ = np.linalg.lstsq(design, y, rcond=None)
        cost = float(cost[0]) if len(cost) else np.inf
        if best is None or cost < best[0]:
            best = (cost, [coef[0], tau, delay, coef[1]])
lower = [-np.inf, ts / 100, 0.0, -np.inf]
upper = [np.inf, 100 * n * ts, n * ts / 2, np.inf]
fit = least_squares(residuals, best[1], bounds=(lower, upper), x_scale="jac")
gain, tau, delay, offset = fit.x
print(f"gain {gain:.6g} m/V, tau {tau:.6g} s, delay {delay:.6g} s, offset {offset:.6g} m, "
      f"RMS {np.sqrt(np.mean(fit.fun ** 2)):.4g} m, {fit.nfev} evaluations")
