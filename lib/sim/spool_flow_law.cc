#include "sim/spool_flow_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace valvemap::sim {

SpoolFlowLaw::SpoolFlowLaw(const MeteringEdgeParameters& edge, const FluidParameters& fluid)
    : edge_(edge), fluid_(fluid) {
  SetTemperature(fluid.reference_temperature_degC);
}

void SpoolFlowLaw::SetTemperature(double temperature_degC) {
  viscosity_m2_per_s_ = fluid_.viscosity_m2_per_s * std::exp(-fluid_.viscosity_slope_per_degC *
                                                             (temperature_degC - fluid_.reference_temperature_degC));
  const double dynamic_viscosity_Pa_s = fluid_.density_kg_per_m3 * viscosity_m2_per_s_;
  const double c = edge_.radial_clearance_m;
  leakage_coefficient_ = std::numbers::pi * edge_.spool_diameter_m * c * c * c / (12.0 * dynamic_viscosity_Pa_s);
}

EdgeFlow SpoolFlowLaw::Orifice(double area_m2, double hydraulic_diameter_m, double dp_abs_Pa) const {
  // Q = Cd_inf tanh(k sigma) A sigma with sigma = sqrt(2 dp / rho), k sigma = 2 lambda / lambda_crit.
  const double rho = fluid_.density_kg_per_m3;
  const double sigma = std::sqrt(2.0 * dp_abs_Pa / rho);
  const double k = 2.0 * hydraulic_diameter_m / (viscosity_m2_per_s_ * edge_.critical_flow_number);
  const double ks = k * sigma;
  const double t = std::tanh(ks);
  // tanh(k sigma) / sigma -> k as sigma -> 0 (the laminar limit): finite slope at dp = 0.
  const double t_over_sigma = ks < 1e-8 ? k : t / sigma;
  const double cd_a = flow_gain_ * edge_.discharge_coefficient * area_m2;
  return {cd_a * t * sigma, cd_a * (k * (1.0 - t * t) + t_over_sigma) / rho};
}

EdgeFlow SpoolFlowLaw::Edge(double s, double dp_Pa) const {
  const double dp_abs = std::abs(dp_Pa);
  const double sign = dp_Pa < 0.0 ? -1.0 : 1.0;
  const double seal_length = std::max(edge_.overlap_m - s, edge_.min_seal_length_m);
  EdgeFlow flow{leakage_coefficient_ / seal_length * dp_abs, leakage_coefficient_ / seal_length};
  const double notch_opening = std::min(s - edge_.overlap_m, edge_.notch_end_m - edge_.overlap_m);
  if (notch_opening > 0.0) {
    const EdgeFlow notch = Orifice(edge_.notch_area_gradient_m * notch_opening, 2.0 * notch_opening, dp_abs);
    flow.q_m3_per_s += notch.q_m3_per_s;
    flow.dq_ddp_m3_per_s_Pa += notch.dq_ddp_m3_per_s_Pa;
  }
  const double full_opening = s - edge_.notch_end_m;
  if (full_opening > 0.0) {
    const EdgeFlow full = Orifice(edge_.full_area_gradient_m * full_opening, 2.0 * full_opening, dp_abs);
    flow.q_m3_per_s += full.q_m3_per_s;
    flow.dq_ddp_m3_per_s_Pa += full.dq_ddp_m3_per_s_Pa;
  }
  flow.q_m3_per_s *= sign;
  return flow;
}

ValveFlows SpoolFlowLaw::Flows(double x_m, double ps_Pa, double pa_Pa, double pb_Pa, double pt_Pa) const {
  return {Edge(x_m, ps_Pa - pa_Pa).q_m3_per_s, Edge(-x_m, pa_Pa - pt_Pa).q_m3_per_s,
          Edge(-x_m, ps_Pa - pb_Pa).q_m3_per_s, Edge(x_m, pb_Pa - pt_Pa).q_m3_per_s};
}

double SpoolFlowLaw::MeterInFlow(double x_m, double dp_Pa) const { return Edge(std::abs(x_m), dp_Pa).q_m3_per_s; }

}  // namespace valvemap::sim
