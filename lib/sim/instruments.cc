#include "sim/instruments.h"

#include <cmath>
#include <numbers>

namespace valvemap::sim {

Instruments::Instruments(const SensorParameters& sensors, double period_s, std::uint64_t seed, std::uint64_t stream)
    : sensors_(sensors), period_s_(period_s), noise_(seed, stream) {
  // The mains phase relative to the start of the run is random, like the rig's.
  mains_phase_rad_ = 2.0 * std::numbers::pi * noise_.Uniform();
}

double Instruments::Quantise(double value, double quantum) const {
  return quantum > 0.0 ? quantum * std::round(value / quantum) : value;
}

double Instruments::Pressure(double truth_Pa, double t_s, double phase_rad) {
  const double mains =
      sensors_.mains_amplitude_Pa * std::sin(2.0 * std::numbers::pi * sensors_.mains_frequency_Hz * t_s + phase_rad);
  return Quantise(truth_Pa + mains + sensors_.pressure_noise_Pa * noise_.Normal(), sensors_.pressure_quantum_Pa);
}

SensorReadings Instruments::Read(const PlantState& s) {
  SensorReadings r;
  r.t_s = s.t_s;
  r.spool_m = Quantise(s.spool_m + sensors_.lvdt_noise_m * noise_.Normal(), sensors_.lvdt_quantum_m);
  // Every pressure channel (the spool-end dP one is a differential transducer) picks up the
  // same mains field.
  r.pilot_pressure_Pa = Pressure(s.pilot_pressure_Pa, s.t_s, mains_phase_rad_);
  r.supply_Pa = Pressure(s.supply_Pa, s.t_s, mains_phase_rad_);
  r.port_a_Pa = Pressure(s.port_a_Pa, s.t_s, mains_phase_rad_);
  r.port_b_Pa = Pressure(s.port_b_Pa, s.t_s, mains_phase_rad_);
  r.tank_Pa = Pressure(s.tank_Pa, s.t_s, mains_phase_rad_);
  r.meter_in_drop_Pa = s.spool_m >= 0.0 ? r.supply_Pa - r.port_a_Pa : r.supply_Pa - r.port_b_Pa;

  // Flow meter: exact first-order lag over one period, then noise, floor, spikes, quantum.
  if (first_) {
    flow_lagged_m3_per_s_ = s.metered_flow_m3_per_s;
    first_ = false;
  } else if (sensors_.flow_time_constant_s > 0.0) {
    const double keep = std::exp(-period_s_ / sensors_.flow_time_constant_s);
    flow_lagged_m3_per_s_ = keep * flow_lagged_m3_per_s_ + (1.0 - keep) * s.metered_flow_m3_per_s;
  } else {
    flow_lagged_m3_per_s_ = s.metered_flow_m3_per_s;
  }
  double flow = flow_lagged_m3_per_s_ * (1.0 + sensors_.flow_noise_fraction * noise_.Normal());
  if (std::abs(flow) < sensors_.flow_floor_m3_per_s) flow = 0.0;
  if (noise_.Uniform() < sensors_.flow_spike_probability) {
    flow += sensors_.flow_spike_fraction * sensors_.flow_full_scale_m3_per_s;
  }
  r.flow_m3_per_s = Quantise(flow, sensors_.flow_quantum_m3_per_s);

  r.cylinder_m =
      Quantise(s.cylinder_m + sensors_.cylinder_lvdt_noise_m * noise_.Normal(), sensors_.cylinder_lvdt_quantum_m);
  r.angle_rad = Quantise(s.angle_rad + sensors_.rvdt_noise_rad * noise_.Normal(), sensors_.rvdt_quantum_rad);
  r.temperature_degC = Quantise(s.temperature_degC + sensors_.thermocouple_noise_degC * noise_.Normal(),
                                sensors_.thermocouple_quantum_degC);
  return r;
}

}  // namespace valvemap::sim
