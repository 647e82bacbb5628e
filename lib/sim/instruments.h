// The rig's instruments: each turns the true plant state into a reading, with the defects of
// a real one (rig.h SensorParameters): LVDTs and RVDT with noise and quantisation, pressure
// transducers with noise, quantisation and 60 Hz mains pickup (Sec. 2.2.2.1), a flow meter with
// a first-order lag, a resolution floor (reads 0 below it, Fig. 3.3 note), noise and rare
// spikes, a thermocouple. Read() is called once per control period (it advances the flow
// meter's lag by that period) and draws its noise from the run's NoiseSource in a fixed order.
#pragma once

#include <cstdint>

#include "signal/noise_source.h"
#include "sim/plant_state.h"
#include "sim/rig.h"

namespace valvemap::sim {

class Instruments {
 public:
  Instruments(const SensorParameters& sensors, double period_s, std::uint64_t seed, std::uint64_t stream);

  SensorReadings Read(const PlantState& truth);

 private:
  double Quantise(double value, double quantum) const;
  double Pressure(double truth_Pa, double t_s, double phase_rad);

  SensorParameters sensors_;
  double period_s_ = 0.0;
  NoiseSource noise_;
  double mains_phase_rad_ = 0.0;
  double flow_lagged_m3_per_s_ = 0.0;
  bool first_ = true;
};

}  // namespace valvemap::sim
