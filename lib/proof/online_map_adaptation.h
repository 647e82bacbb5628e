// The controller's side of the online map update in the closed loop (valvesim lffc --drift):
// what a firmware would run beside vm_feedforward_step each period, with the runtime's
// vm_steady_flow_step and vm_map_update_step (thesis future work 3).
//  - Flow estimate: the cylinder LVDT's velocity, the least-squares slope of its last
//    2 h + 1 readings (signal/centred_slope.h, read at the window's centre: h periods old),
//    times the cap-side piston area, the route of valvemap fit --flow-from-displacement
//    (leakage and compressibility neglected, Sec. 5.2).
//  - The edge the flow passes: meter-in (supply -> cap side, spool > 0, extending) at opening x
//    and dP = P_supply - P_cap; meter-out (cap side -> tank, spool < 0, retracting) at opening
//    |x| - bias and dP = P_cap - P_tank. Each edge's map adapts on its own, gated by its zone.
//  - The readings of the same instant as the velocity (h periods old) give x and dP, so the
//    three belong together; the gate demands that x and Q have held still over its window.
#pragma once

#include <array>
#include <cstdint>
#include <deque>

#include "base/error.h"
#include "export/map_adaptation.h"
#include "runtime/runtime.h"
#include "sim/plant_state.h"

namespace valvemap::proof {

class OnlineMapAdaptation {
 public:
  // For `controller`'s two maps and zones, at the control period `period_s`, with the velocity
  // window's half width `half_window` (periods). kUsage for options out of range; kBadInput when
  // the runtime refuses to start from one of the maps (vm_map_update_init).
  static Expected<OnlineMapAdaptation> Make(const vm_feedforward_controller& controller,
                                            const MapAdaptationOptions& options, double period_s, int half_window);

  // One control period: the readings now. Updates the active edge's map when the gates let it.
  void Step(const sim::SensorReadings& reading);

  // A new motion starts (the arm was moved to its start): the velocity window and the gates
  // begin afresh; the adapted maps are kept.
  void Restart();

  // The adapted maps into controller->metering (meter-in and meter-out).
  void Apply(vm_feedforward_controller* controller) const;

  // Accepted updates so far, meter-in and meter-out; C1, C2, C4, C5 over their exported values.
  std::array<std::uint32_t, 2> updates() const { return {edges_[0].update.updates, edges_[1].update.updates}; }
  std::array<double, 4> ratios(int edge) const;

 private:
  struct Edge {
    vm_map_update_state update{};
    vm_steady_flow_state steady{};
  };
  OnlineMapAdaptation() = default;

  std::array<Edge, 2> edges_;  // meter-in, meter-out
  vm_zone zone_in_{}, zone_out_{};
  vm_steady_flow_gate gate_{};
  double period_s_ = 0.0;
  double piston_area_m2_ = 0.0;
  double meter_out_bias_m_ = 0.0;
  int half_window_ = 1;
  std::deque<sim::SensorReadings> window_;  // the last 2 h + 1 readings
};

}  // namespace valvemap::proof
