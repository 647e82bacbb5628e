#include "frf/model_figures.h"

#include <cmath>
#include <limits>

#include "frf/crossing_frequencies.h"
#include "signal/parameter_covariance.h"

namespace valvemap {
namespace {

struct FigureName {
  const char* name;
  const char* label;
  const char* unit;
};
constexpr FigureName kNames[] = {{"dominant_pole_rad_s", "dominant pole |p|", "rad/s"},
                                 {"bandwidth_3db_hz", "-3 dB frequency", "Hz"},
                                 {"phase_90_hz", "-90 deg frequency", "Hz"}};

// The three figures of the model with parameters `p` (its ParameterNames() order); NaN where a
// crossing is not found.
std::vector<double> Figures(const ProcessModelSpec& spec, std::span<const double> p, double ts_s) {
  const ProcessModel model{spec, {p.begin(), p.end()}};
  const TransferFunction g = model.ToTransferFunction();
  const double nyquist_hz = 0.5 / ts_s;
  const CrossingFigures crossings = ModelCrossings(g, model.delay_s(), 1e-6 * nyquist_hz, nyquist_hz);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {std::abs(DominantPole(g)), crossings.bandwidth_3db.found ? crossings.bandwidth_3db.f_hz : nan,
          crossings.phase_90.found ? crossings.phase_90.f_hz : nan};
}

}  // namespace

std::vector<DerivedFigure> ProcessModelFigures(const ProcessFit& fit, double ts_s) {
  const std::vector<double>& own = fit.model.parameters;
  const std::vector<double> values = Figures(fit.model.spec, own, ts_s);
  std::vector<double> errors(values.size(), std::numeric_limits<double>::quiet_NaN());
  if (fit.fit.uncertainty) {
    errors = PropagatedStandardErrors([&](std::span<const double> p) { return Figures(fit.model.spec, p, ts_s); }, own,
                                      *fit.fit.uncertainty);
  }
  std::vector<DerivedFigure> figures;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    DerivedFigure figure{kNames[i].name, kNames[i].label, kNames[i].unit, values[i], std::nullopt, std::nullopt};
    if (std::isfinite(errors[i])) {
      figure.standard_error = errors[i];
      figure.half_width_95 = StudentT975(fit.fit.uncertainty->dof) * errors[i];
    }
    figures.push_back(figure);
  }
  return figures;
}

nlohmann::ordered_json DerivedFiguresJson(const std::vector<DerivedFigure>& figures) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const DerivedFigure& figure : figures) {
    json[figure.name] = {
        {"value", figure.value},
        {"standard_error", figure.standard_error ? nlohmann::json(*figure.standard_error) : nlohmann::json()},
        {"ci95", figure.half_width_95 ? nlohmann::json::array({figure.value - *figure.half_width_95,
                                                               figure.value + *figure.half_width_95})
                                      : nlohmann::json()}};
  }
  return json;
}

}  // namespace valvemap
