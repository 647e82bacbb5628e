#!/usr/bin/python3
"""Independent oracle for the multi-record p2u fits of the Linköping actuator record in quarters.

Not run by the suite: it prints the figures tests/sysid_command_test.cc pins (needs Debian's
python3-scipy). The model is the process model p2u, y = K / (Tw^2 s^2 + 2 zeta Tw s + 1) u + y0
(the p2ud fits leave the dead time at 0), sampled with a zero-order hold at Ts = 1 (the record
has no time column). Each fitting record starts at rest at its first input sample plus a free
initial state, and has its own offset; gain, offsets and initial states enter linearly, so the
cost is a function of (Tw, zeta) only. A dense grid finds the global basin, Nelder-Mead the
minimum. Each validation record is simulated with the fitted dynamics and gain from its own
least-squares initial state and offset.
    /usr/bin/python3 tests/oracles/actuator_quarters.py
"""
import numpy as np
import scipy.optimize
import scipy.signal

RECORD = "data/external/hydraulic-actuator-sjoberg/actuator.csv"


def regressors(u, tw, zeta):
    """Columns of y: unit-gain forced response from rest at u[0], a constant, the free response."""
    a = np.array([[0.0, 1.0], [-1.0 / tw**2, -2.0 * zeta / tw]])
    b = np.array([[0.0], [1.0 / tw**2]])
    ad, bd, cd, _, _ = scipy.signal.cont2discrete((a, b, np.array([[1.0, 0.0]]), np.zeros((1, 1))), 1.0, "zoh")
    x, free = np.array([u[0], 0.0]), np.eye(2)
    columns = np.zeros((len(u), 4))
    for k, uk in enumerate(u):
        columns[k] = [cd[0] @ x, 1.0, *(cd[0] @ free)]
        x, free = ad @ x + bd[:, 0] * uk, ad @ free
    return columns


def fit_pct(y, simulated):
    return 100.0 * (1.0 - np.linalg.norm(y - simulated) / np.linalg.norm(y - y.mean()))


def estimate(records, tw, zeta):
    """Shared gain, per-record offset and initial state by least squares: (cost, gain, fit %)."""
    rows = sum(len(u) for u, _ in records)
    design, row = np.zeros((rows, 1 + 3 * len(records))), 0
    for i, (u, _) in enumerate(records):
        c = regressors(u, tw, zeta)
        design[row:row + len(u), 0] = c[:, 0]
        design[row:row + len(u), 1 + 3 * i:4 + 3 * i] = c[:, 1:]
        row += len(u)
    y = np.concatenate([y for _, y in records])
    theta = np.linalg.lstsq(design, y, rcond=None)[0]
    residual = y - design @ theta
    return residual @ residual, theta[0], fit_pct(y, design @ theta)


def validate(records, tw, zeta, gain):
    measured, simulated = [], []
    for u, y in records:
        c = regressors(u, tw, zeta)
        forced = gain * c[:, 0]
        theta = np.linalg.lstsq(c[:, 1:], y - forced, rcond=None)[0]
        measured.append(y)
        simulated.append(forced + c[:, 1:] @ theta)
    return fit_pct(np.concatenate(measured), np.concatenate(simulated))


def main():
    data = np.genfromtxt(RECORD, delimiter=",", names=True)
    quarters = [(data["u"][i * 256:(i + 1) * 256], data["p"][i * 256:(i + 1) * 256]) for i in range(4)]
    grid = [(tw, zeta) for tw in np.exp(np.linspace(np.log(0.3), np.log(30.0), 60)) for zeta in np.linspace(0.005, 1.0, 40)]
    for fitted, validated in [((1, 3), (2, 4)), ((1, 2), (3, 4)), ((2, 4), (1, 3)), ((3, 4), (1, 2))]:
        records = [quarters[q - 1] for q in fitted]
        start = min(grid, key=lambda p: estimate(records, *p)[0])
        best = scipy.optimize.minimize(lambda p: estimate(records, *p)[0], start, method="Nelder-Mead",
                                       options={"xatol": 1e-7, "fatol": 1e-10}).x
        _, gain, estimation = estimate(records, *best)
        validation = validate([quarters[q - 1] for q in validated], *best, gain)
        print(f"fit {fitted} validate {validated}: Tw {best[0]:.4f} zeta {best[1]:.4f} K {gain:.4f} "
              f"estimation {estimation:.3f} % validation {validation:.3f} %")


if __name__ == "__main__":
    main()
