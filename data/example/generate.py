#!/usr/bin/env python3
"""Writes static_test.csv: a small synthetic static flow test, the checked-in example that
scripts/demo and the `valvemap info` tests read until the rig simulator's data lands.

Truth: the modified turbulent orifice map of the thesis (eq 3.8) with S_optimized
(thesis-digest.md, Ch. 3), Q = [(C1 + C2 e^(C3 x)) dP + C4 + C5 e^(C6 x)] x sqrt(dP), SI units.
Procedure (digest, static test): fixed spool positions 1.4, 1.8, 2.2, 2.6 mm; at each, five
load-pressure increments; 0.2 s per increment at 100 Hz. Supply 650 psi on port A; dP = pA - pB.
Noise: Gaussian, seeded (random.seed(2)), 0.5 psi on each pressure and 0.05 L/min on flow; spool,
time and command are exact. Run: python3 data/example/generate.py > data/example/static_test.csv
"""
import math
import random

C = [2.0661e-11, 6.7309e-11, -11598.0, 6.313e-4, 3.0e-3, -12785.0]  # S_optimized, eq 3.8
PSI_PA = 6894.757293168361
LPM_M3S = 1e-3 / 60.0
SUPPLY_PSI = 650.0
SPOOL_MM = [1.4, 1.8, 2.2, 2.6]
DP_MPA = [0.04, 0.08, 0.12, 0.16, 0.20]  # keeps Q within ~0..7e-4 m^3/s, the fit range of S_optimized
RATE_HZ = 100
SAMPLES_PER_STEP = 20
VOLTS_PER_MM = 2.5  # command scaling of the spool loop: 10 V at 4 mm (the spool's saturation)


def flow_m3s(x_m, dp_pa):
    k = (C[0] + C[1] * math.exp(C[2] * x_m)) * dp_pa + C[3] + C[4] * math.exp(C[5] * x_m)
    return k * x_m * math.sqrt(dp_pa)


def main():
    random.seed(2)
    print("# valvemap example, a synthetic static flow test (data/example/generate.py)")
    print(f"# supply pressure: {SUPPLY_PSI:g} psi")
    print("# oil temperature: 36 degC")
    print("# rig: synthetic, eq 3.8 with S_optimized")
    print("time [s],spool [mm],p_a [psi],p_b [psi],flow [L/min],cmd [V],T [°C]")
    n = 0
    for x_mm in SPOOL_MM:
        for dp_mpa in DP_MPA:
            pb_psi = SUPPLY_PSI - dp_mpa * 1e6 / PSI_PA
            q_lpm = flow_m3s(x_mm * 1e-3, dp_mpa * 1e6) / LPM_M3S
            for _ in range(SAMPLES_PER_STEP):
                print(f"{n / RATE_HZ:.2f},{x_mm:.3f},"
                      f"{SUPPLY_PSI + random.gauss(0, 0.5):.2f},{pb_psi + random.gauss(0, 0.5):.2f},"
                      f"{q_lpm + random.gauss(0, 0.05):.3f},{x_mm * VOLTS_PER_MM:.3f},36.0")
                n += 1


main()
