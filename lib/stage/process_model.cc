#include "stage/process_model.h"

#include <algorithm>
#include <cctype>

namespace valvemap {

std::string ProcessModelSpec::ToString() const {
  // Appended piecewise: "p" + std::to_string(...) trips g++ 12's false -Wrestrict.
  std::string text = "p";
  text += std::to_string(poles);
  if (underdamped) text += 'u';
  if (zero) text += 'z';
  if (delay) text += 'd';
  return text;
}

std::vector<std::string> ProcessModelSpec::ParameterNames() const {
  std::vector<std::string> names{"gain"};
  if (underdamped) {
    names.insert(names.end(), {"tw_s", "zeta"});
    if (poles == 3) names.push_back("tp3_s");
  } else {
    for (int i = 1; i <= poles; ++i) {
      std::string name = "tp";
      name += std::to_string(i);
      name += "_s";
      names.push_back(name);
    }
  }
  if (zero) names.push_back("tz_s");
  if (delay) names.push_back("delay_s");
  names.push_back("offset");
  return names;
}

Expected<ProcessModelSpec> ProcessModelSpecFromString(const std::string& text) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  ProcessModelSpec spec;
  const auto bad = [&] {
    return UsageError("unknown model \"" + text +
                      "\" (expected p1, p2, p3 with optional u (underdamped pair, p2/p3), z (zero), "
                      "d (dead time), e.g. p1d, p2ud, p3z; or arx:na,nb,nk)");
  };
  if (lower.size() < 2 || lower[0] != 'p' || lower[1] < '1' || lower[1] > '3') return bad();
  spec.poles = lower[1] - '0';
  std::size_t i = 2;
  if (i < lower.size() && lower[i] == 'u') spec.underdamped = true, ++i;
  if (i < lower.size() && lower[i] == 'z') spec.zero = true, ++i;
  if (i < lower.size() && lower[i] == 'd') spec.delay = true, ++i;
  if (i != lower.size() || (spec.underdamped && spec.poles < 2)) return bad();
  return spec;
}

LtiResponse ProcessResponse(const ProcessModelSpec& spec, std::span<const double> p) {
  std::size_t i = 0;
  const double gain = p[i++];
  std::vector<double> denominator{1.0};
  if (spec.underdamped) {
    const double tw = p[i++], zeta = p[i++];
    denominator = MultiplyPolynomials(denominator, {tw * tw, 2.0 * zeta * tw, 1.0});
    if (spec.poles == 3) denominator = MultiplyPolynomials(denominator, {p[i++], 1.0});
  } else {
    for (int k = 0; k < spec.poles; ++k) denominator = MultiplyPolynomials(denominator, {p[i++], 1.0});
  }
  std::vector<double> numerator{gain};
  if (spec.zero) numerator = {gain * p[i++], gain};
  const double delay = spec.delay ? p[i++] : 0.0;
  return {{numerator, denominator}, delay, p[i]};
}

TransferFunction ProcessModel::ToTransferFunction() const { return ProcessResponse(spec, parameters).g; }
double ProcessModel::delay_s() const { return ProcessResponse(spec, parameters).delay_s; }

}  // namespace valvemap
