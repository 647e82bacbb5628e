// The virtual valve's physical flow law: what the rig's oil really does, independent of any
// valve map the toolkit fits (never the six-coefficient eq 3.8: fitting it to itself proves
// nothing). SI: positions m, pressures Pa, flows m^3/s, temperature degC.
//
// One metering edge at edge position s (s = x for the P->A and B->T edges, s = -x for P->B and
// A->T), opening u = s - overlap:
//  - notch orifice (u > 0): area w_n min(u, u_n), u_n = notch_end - overlap, hydraulic
//    diameter 2 min(u, u_n) (a slot);
//  - full-edge orifice (s > notch_end): area w_f (s - notch_end), hydraulic diameter
//    2 (s - notch_end); the flow area rises slowly, then fast (abrupt change, Sec. 3.2.3);
//  - each orifice: Q = Cd(lambda) A sqrt(2 |dp| / rho) sign(dp) (eq 3.2) with the discharge
//    coefficient rising with the flow number lambda = D_h sqrt(2 |dp| / rho) / nu (a Reynolds
//    number): Cd = Cd_inf tanh(2 lambda / lambda_crit) (Borutzky, Barnard & Thoma 2002), laminar
//    (Q proportional to dp, eq 3.3) at small lambda, turbulent (eq 3.2) at large;
//  - leakage through the radial clearance c along the covered length L = max(overlap - s, L_min):
//    Q = pi D c^3 dp / (12 mu L) (laminar annulus), so there is flow at null.
// Viscosity nu(T) = nu_ref exp(-slope (T - T_ref)).
// A flow-gain factor g (SetFlowGain, 1 unless set) scales the orifice flows (not the leakage):
// the drift of a valve's flow law in service, as erosion of the edges or a hot-oil change of the
// discharge coefficient would give (thesis future work 3; sim/flow_gain_drift.h).
#pragma once

#include "sim/rig.h"

namespace valvemap::sim {

// Flow through an edge and its derivative with respect to the pressure drop across it.
struct EdgeFlow {
  double q_m3_per_s = 0.0;
  double dq_ddp_m3_per_s_Pa = 0.0;  // > 0 always (leakage keeps it so)
};

// Flows at the four metering edges for spool position x and port pressures.
struct ValveFlows {
  double p_to_a_m3_per_s = 0.0;
  double a_to_t_m3_per_s = 0.0;
  double p_to_b_m3_per_s = 0.0;
  double b_to_t_m3_per_s = 0.0;
};

class SpoolFlowLaw {
 public:
  SpoolFlowLaw(const MeteringEdgeParameters& edge, const FluidParameters& fluid);

  // Sets the oil temperature [degC] (viscosity); the constructor starts at the reference.
  void SetTemperature(double temperature_degC);

  // Sets the flow-gain factor g > 0 of the orifice flows (1: the law as built).
  void SetFlowGain(double factor) { flow_gain_ = factor; }

  // Flow from the high side to the low side of one edge at edge position s [m] with pressure
  // drop dp [Pa] (negative dp gives negative flow).
  EdgeFlow Edge(double edge_position_m, double dp_Pa) const;

  // The four edges at spool position x with supply, port and tank pressures.
  ValveFlows Flows(double x_m, double ps_Pa, double pa_Pa, double pb_Pa, double pt_Pa) const;

  // Flow through the meter-in edge (P->A for x >= 0, P->B for x < 0) at |x| and dp: the
  // quantity the static-flow and low-flow tests map. The noise-free truth for fit/zone tests.
  double MeterInFlow(double x_m, double dp_Pa) const;

 private:
  EdgeFlow Orifice(double area_m2, double hydraulic_diameter_m, double dp_abs_Pa) const;

  MeteringEdgeParameters edge_;
  FluidParameters fluid_;
  double viscosity_m2_per_s_ = 0.0;
  double flow_gain_ = 1.0;
  double leakage_coefficient_ = 0.0;  // pi D c^3 / (12 mu) [m^4/(Pa s)], divided by L
};

}  // namespace valvemap::sim
