#include "proof/online_map_adaptation.h"

#include <cmath>
#include <vector>

#include "signal/centred_slope.h"

namespace valvemap::proof {

Expected<OnlineMapAdaptation> OnlineMapAdaptation::Make(const vm_feedforward_controller& controller,
                                                        const MapAdaptationOptions& options, double period_s,
                                                        int half_window) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  VALVEMAP_CHECK(period_s > 0.0 && half_window >= 1);
  OnlineMapAdaptation a;
  const vm_map_update_config config = options.Config();
  if (vm_map_update_init(&a.edges_[0].update, &controller.metering.meter_in, &config) != VM_OK ||
      vm_map_update_init(&a.edges_[1].update, &controller.metering.meter_out, &config) != VM_OK) {
    return BadInput(
        "the online map update cannot start from the controller's maps (it needs C1, C2, C4, C5 "
        "nonzero, a domain with dP_min > 0 and Q_max > 0, and the flow rising with the opening)");
  }
  a.zone_in_ = controller.zone;
  a.zone_out_ = controller.zone_meter_out;
  a.gate_ = options.Gate();
  a.period_s_ = period_s;
  a.piston_area_m2_ = controller.arm.piston_area_m2;
  a.meter_out_bias_m_ = controller.metering.meter_out_bias_m;
  a.half_window_ = half_window;
  return a;
}

void OnlineMapAdaptation::Restart() {
  window_.clear();
  for (Edge& e : edges_) e.steady = {};
}

void OnlineMapAdaptation::Step(const sim::SensorReadings& reading) {
  const std::size_t size = static_cast<std::size_t>(2 * half_window_ + 1);
  window_.push_back(reading);
  if (window_.size() > size) window_.pop_front();
  if (window_.size() < size) return;
  std::vector<double> lvdt;
  for (const sim::SensorReadings& r : window_) lvdt.push_back(r.cylinder_m);
  const double velocity = CentredSlope(lvdt, period_s_, half_window_)[static_cast<std::size_t>(half_window_)];
  const sim::SensorReadings& at = window_[static_cast<std::size_t>(half_window_)];  // the slope's instant
  const double flow = piston_area_m2_ * velocity;                                   // + into the cap side
  // Meter-in when the spool opens P -> A and oil flows in; meter-out when it opens A -> T and
  // oil flows out. Anything else (the spool in the overlap, a flow against the opening) says
  // nothing about either edge: both gates close.
  const bool meter_in = at.spool_m > 0.0 && flow > 0.0;
  const bool meter_out = at.spool_m < 0.0 && flow < 0.0;
  const double x = meter_in ? at.spool_m : -at.spool_m - meter_out_bias_m_;
  const double dp = meter_in ? at.supply_Pa - at.port_a_Pa : at.port_a_Pa - at.tank_Pa;
  for (int edge = 0; edge < 2; ++edge) {
    Edge& e = edges_[static_cast<std::size_t>(edge)];
    if (!(edge == 0 ? meter_in : meter_out)) {
      e.steady = {};
      continue;
    }
    const vm_real q = static_cast<vm_real>(std::abs(flow));
    const int32_t steady = vm_steady_flow_step(&gate_, &e.steady, x, q, period_s_);
    vm_map_update_step(&e.update, edge == 0 ? &zone_in_ : &zone_out_, x, dp, q, steady);
  }
}

void OnlineMapAdaptation::Apply(vm_feedforward_controller* controller) const {
  controller->metering.meter_in = *vm_map_update_map(&edges_[0].update);
  controller->metering.meter_out = *vm_map_update_map(&edges_[1].update);
}

std::array<double, 4> OnlineMapAdaptation::ratios(int edge) const {
  const vm_map_update_state& s = edges_[static_cast<std::size_t>(edge)].update;
  return {s.theta[0], s.theta[1], s.theta[2], s.theta[3]};
}

}  // namespace valvemap::proof
