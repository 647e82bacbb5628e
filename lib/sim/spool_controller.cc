#include "sim/spool_controller.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace valvemap::sim {
namespace {

// PI with clamping anti-wind-up: the integral only grows while the output is not saturated.
class ClampedPi {
 public:
  ClampedPi(double kp, double ki, double limit, double period_s)
      : kp_(kp), ki_(ki), limit_(limit), period_s_(period_s) {}
  double Update(double error) {
    const double candidate = integral_ + ki_ * error * period_s_;
    const double output = kp_ * error + candidate;
    if (std::abs(output) < limit_) integral_ = candidate;
    return std::clamp(kp_ * error + integral_, -limit_, limit_);
  }

 private:
  double kp_, ki_, limit_, period_s_;
  double integral_ = 0.0;
};

}  // namespace

Controller MakeSpoolPositionController(std::function<double(double)> reference, const SpoolLoopGains& g,
                                       double period_s) {
  auto pi = std::make_shared<ClampedPi>(g.proportional_V_per_m, g.integral_V_per_m_s, g.command_limit_V, period_s);
  return [pi, reference = std::move(reference)](const SensorReadings& r) {
    return pi->Update(reference(r.t_s) - r.spool_m);
  };
}

Controller MakeCylinderPositionController(std::function<double(double)> reference, const CylinderLoopGains& c,
                                          const SpoolLoopGains& s, double period_s) {
  auto outer = std::make_shared<ClampedPi>(c.proportional_per_s, c.integral_per_s, c.spool_limit_m, period_s);
  auto inner = std::make_shared<ClampedPi>(s.proportional_V_per_m, s.integral_V_per_m_s, s.command_limit_V, period_s);
  return [outer, inner, c, reference = std::move(reference)](const SensorReadings& r) {
    const double u = outer->Update(reference(r.t_s) - r.cylinder_m);
    // Smooth deadband jump (tanh over a tenth of it): a sign switch would chatter on noise.
    const double spool_reference = u + c.deadband_m * std::tanh(u / (0.1 * c.deadband_m));
    return inner->Update(spool_reference - r.spool_m);
  };
}

}  // namespace valvemap::sim
