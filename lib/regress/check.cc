#include "regress/check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "base/number_text.h"
#include "base/sha256.h"
#include "regress/zone_overlap.h"

namespace valvemap::regress {
namespace {

std::string Quoted(const std::string& text) { return "\"" + text + "\""; }

}  // namespace

std::expected<const nlohmann::json*, std::string> ResolvePointer(const nlohmann::json& document,
                                                                 const std::string& pointer, const std::string& file) {
  if (pointer.empty() || pointer == "/") return &document;
  const nlohmann::json* node = &document;
  std::string resolved;  // the RFC 6901 pointer so far, for messages
  for (std::size_t start = 1; start <= pointer.size();) {
    const std::size_t slash = std::min(pointer.find('/', start), pointer.size());
    const std::string segment = pointer.substr(start, slash - start);
    start = slash + 1;
    if (segment.size() > 2 && segment.front() == '[' && segment.back() == ']' &&
        segment.find('=') != std::string::npos) {
      // [key=value]: the element of the array whose member `key` is the string `value`.
      const std::size_t equals = segment.find('=');
      const std::string key = segment.substr(1, equals - 1);
      const std::string value = segment.substr(equals + 1, segment.size() - equals - 2);
      if (!node->is_array())
        return std::unexpected(resolved + " in " + file + " is not an array (for " + segment + ")");
      const auto match = std::find_if(node->begin(), node->end(), [&](const nlohmann::json& element) {
        return element.is_object() && element.contains(key) && element[key] == value;
      });
      if (match == node->end()) return std::unexpected("no element " + segment + " in " + resolved + " of " + file);
      resolved += "/" + std::to_string(match - node->begin());
      node = &*match;
      continue;
    }
    resolved += "/" + segment;
    nlohmann::json::json_pointer step;
    try {
      step = nlohmann::json::json_pointer("/" + segment);
    } catch (const nlohmann::json::exception&) {
      return std::unexpected("\"" + pointer + "\" is not a JSON pointer");
    }
    if (!node->contains(step)) return std::unexpected(pointer + " not found in " + file);
    node = &node->at(step);
  }
  return node;
}

namespace {

// The number at `pointer` in `document`, or a message saying why there is none.
std::expected<double, std::string> NumberAt(const nlohmann::json& document, const std::string& pointer,
                                            const std::string& file) {
  const auto node = ResolvePointer(document, pointer, file);
  if (!node) return std::unexpected(node.error());
  const nlohmann::json& value = **node;
  if (!value.is_number()) return std::unexpected(pointer + " in " + file + " is not a number (" + value.dump() + ")");
  const double number = value.get<double>();
  if (!std::isfinite(number)) return std::unexpected(pointer + " in " + file + " is not finite");
  return number;
}

std::string FormatPole(std::complex<double> pole) {
  char text[64];
  if (pole.imag() == 0.0) {
    std::snprintf(text, sizeof text, "%.6g", pole.real());
  } else {
    std::snprintf(text, sizeof text, "%.6g%+.6gi", pole.real(), pole.imag());
  }
  return text;
}

std::string FormatPoles(const std::vector<std::complex<double>>& poles) {
  std::string text;
  for (const auto& pole : poles) text += (text.empty() ? "" : ", ") + FormatPole(pole);
  return text + " rad/s";
}

void EvaluatePoles(const Check& check, const nlohmann::json& value, CheckOutcome& outcome) {
  if (!value.is_array()) {
    outcome.message = check.pointer + " in " + check.document + " is not an array of poles";
    return;
  }
  for (const nlohmann::json& pole : value) {
    if (!pole.is_array() || pole.size() != 2 || !pole[0].is_number() || !pole[1].is_number()) {
      outcome.message = check.pointer + " in " + check.document + ": expected poles as [re, im]";
      return;
    }
    outcome.measured_poles.emplace_back(pole[0].get<double>(), pole[1].get<double>());
  }
  SortPolesByMagnitude(outcome.measured_poles);
  std::vector<std::complex<double>> expected = check.expected_poles;
  SortPolesByMagnitude(expected);
  outcome.measured_available = true;
  if (outcome.measured_poles.size() != expected.size()) {
    outcome.message = std::to_string(outcome.measured_poles.size()) + " poles measured (" +
                      FormatPoles(outcome.measured_poles) + "), " + std::to_string(expected.size()) + " expected";
    outcome.measured = std::numeric_limits<double>::infinity();
    return;
  }
  double worst = 0.0;
  std::size_t worst_index = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const double scale = std::abs(expected[i]);
    const double error = std::abs(outcome.measured_poles[i] - expected[i]);
    const double relative =
        scale > 0.0 ? error / scale : (error == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
    if (relative > worst || i == 0) {
      worst = relative;
      worst_index = i;
    }
  }
  outcome.measured = worst;
  outcome.pass = worst <= check.tolerance;
  if (!outcome.pass) {
    outcome.message = "pole " + FormatPole(outcome.measured_poles[worst_index]) + " rad/s is " +
                      WithUnit(100.0 * worst, "%") + " from the expected " + FormatPole(expected[worst_index]) +
                      " rad/s (tolerance " + WithUnit(100.0 * check.tolerance, "%") + ")";
  }
}

void EvaluateScalar(const Check& check, const nlohmann::json& document, CheckOutcome& outcome) {
  auto measured = NumberAt(document, check.pointer, check.document);
  if (!measured) {
    outcome.message = measured.error();
    return;
  }
  outcome.measured = *measured;
  outcome.measured_available = true;
  const double m = *measured;
  const double e = check.expected;
  switch (check.kind) {
    case ToleranceKind::kSigma: {
      auto sigma = NumberAt(document, check.sigma_pointer, check.document);
      if (!sigma) {
        outcome.message = "standard error: " + sigma.error();
        return;
      }
      outcome.sigma = std::abs(*sigma);
      outcome.pass = std::abs(m - e) <= check.tolerance * outcome.sigma;
      if (!outcome.pass) {
        outcome.message = "drifted " +
                          SignificantDigits(outcome.sigma > 0.0 ? std::abs(m - e) / outcome.sigma : INFINITY, 3) +
                          " standard errors (allowed " + WithUnit(check.tolerance, "") + ")";
      }
      return;
    }
    case ToleranceKind::kRelative:
      outcome.pass = std::abs(m - e) <= check.tolerance * std::abs(e);
      if (!outcome.pass) {
        outcome.message = "off by " + WithUnit(e != 0.0 ? 100.0 * (m - e) / std::abs(e) : INFINITY, "%") +
                          " (allowed " + WithUnit(100.0 * check.tolerance, "%") + ")";
      }
      return;
    case ToleranceKind::kAbsolute:
      outcome.pass = std::abs(m - e) <= check.tolerance;
      if (!outcome.pass) outcome.message = "off by " + WithUnit(m - e, check.unit);
      return;
    case ToleranceKind::kMax:
      outcome.pass = m <= check.tolerance;
      if (!outcome.pass) outcome.message = "above the bound " + WithUnit(check.tolerance, check.unit);
      return;
    case ToleranceKind::kMin:
      outcome.pass = m >= check.tolerance;
      if (!outcome.pass) outcome.message = "below the bound " + WithUnit(check.tolerance, check.unit);
      return;
    case ToleranceKind::kLimits:
      if (check.minimum && m < *check.minimum) {
        outcome.message = "below the acceptance limit " + WithUnit(*check.minimum, check.unit);
      } else if (check.maximum && m > *check.maximum) {
        outcome.message = "above the acceptance limit " + WithUnit(*check.maximum, check.unit);
      }
      outcome.pass = outcome.message.empty();
      return;
    default:
      VALVEMAP_CHECK(false);
  }
}

// The text from the first line starting with `from` to the end; nullopt when no line does.
std::optional<std::string_view> TextFrom(std::string_view text, const std::string& from) {
  for (std::size_t start = 0; start < text.size();) {
    if (text.substr(start).starts_with(from)) return text.substr(start);
    const std::size_t newline = text.find('\n', start);
    if (newline == std::string_view::npos) break;
    start = newline + 1;
  }
  return std::nullopt;
}

}  // namespace

void SortPolesByMagnitude(std::vector<std::complex<double>>& poles) {
  std::stable_sort(poles.begin(), poles.end(), [](const auto& a, const auto& b) { return std::abs(a) < std::abs(b); });
}

std::string RoundTripNumber(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  VALVEMAP_CHECK(result.ec == std::errc());
  return std::string(text, result.ptr);  // "34", "0.0047", "1e+22": TOML integers or floats
}

CheckOutcome EvaluateCheck(const Check& check, std::string_view document_text, const nlohmann::json* expected_zone) {
  CheckOutcome outcome;
  const auto finish = [&]() -> CheckOutcome& {
    if (!outcome.message.empty()) outcome.message = "figure " + Quoted(check.figure) + ": " + outcome.message;
    return outcome;
  };
  if (check.kind == ToleranceKind::kSha256) {
    const std::optional<std::string_view> digested = TextFrom(document_text, check.digest_from);
    if (!digested) {
      outcome.message = "no line of " + check.document + " starts with " + Quoted(check.digest_from);
      return finish();
    }
    outcome.measured_text = Sha256Hex(*digested);
    outcome.measured_available = true;
    outcome.pass = outcome.measured_text == check.expected_text;
    if (!outcome.pass) outcome.message = check.document + " changed (SHA-256 " + outcome.measured_text + ")";
    return finish();
  }
  const nlohmann::json document = nlohmann::json::parse(document_text, nullptr, false);
  if (document.is_discarded()) {
    outcome.message = check.document + " is not a JSON document";
    return finish();
  }
  switch (check.kind) {
    case ToleranceKind::kPoles: {
      const auto node = ResolvePointer(document, check.pointer, check.document);
      if (!node) {
        outcome.message = node.error();
        return finish();
      }
      EvaluatePoles(check, **node, outcome);
      return finish();
    }
    case ToleranceKind::kZoneIou: {
      const auto node = ResolvePointer(document, check.pointer, check.document);
      if (!node) {
        outcome.message = node.error();
        return finish();
      }
      const nlohmann::json& measured_document = **node;
      Expected<ZoneOutline> measured = ReadZoneOutline(measured_document, check.document);
      if (!measured) {
        outcome.message = measured.error().message;
        return finish();
      }
      outcome.measured_zone = ZoneOutlineDocument(measured_document);
      if (expected_zone == nullptr) {
        outcome.message = "the expected zone " + check.expected_text + " could not be read";
        return finish();
      }
      Expected<ZoneOutline> expected = ReadZoneOutline(*expected_zone, check.expected_text);
      if (!expected) {
        outcome.message = expected.error().message;
        return finish();
      }
      outcome.measured = ZoneIntersectionOverUnion(expected->polygons, measured->polygons, expected->scales);
      outcome.measured_available = true;
      outcome.pass = outcome.measured >= check.tolerance;
      if (!outcome.pass)
        outcome.message = "the zone moved: IoU with " + check.expected_text + " below " + WithUnit(check.tolerance, "");
      return finish();
    }
    default:
      EvaluateScalar(check, document, outcome);
      return finish();
  }
}

std::string FormatExpected(const Check& check) {
  switch (check.kind) {
    case ToleranceKind::kPoles: {
      std::vector<std::complex<double>> poles = check.expected_poles;
      SortPolesByMagnitude(poles);
      return FormatPoles(poles);
    }
    case ToleranceKind::kZoneIou:
      return "zone of " + check.expected_text;
    case ToleranceKind::kSha256:
      return check.expected_text.substr(0, 16);
    case ToleranceKind::kLimits:
      return "-";
    default:
      return WithUnit(check.expected, check.unit);
  }
}

std::string FormatMeasured(const Check& check, const CheckOutcome& outcome) {
  if (!outcome.measured_available) return "-";
  switch (check.kind) {
    case ToleranceKind::kPoles:
      return FormatPoles(outcome.measured_poles);
    case ToleranceKind::kZoneIou:
      return "IoU " + WithUnit(outcome.measured, "");
    case ToleranceKind::kSha256:
      return outcome.measured_text.substr(0, 16);
    default:
      return WithUnit(outcome.measured, check.unit);
  }
}

std::string FormatTolerance(const Check& check, const CheckOutcome& outcome) {
  switch (check.kind) {
    case ToleranceKind::kSigma: {
      std::string text = "+- " + WithUnit(check.tolerance, "") + " sigma";
      if (outcome.measured_available) text += " (" + WithUnit(check.tolerance * outcome.sigma, check.unit) + ")";
      return text;
    }
    case ToleranceKind::kRelative:
      return "+- " + WithUnit(100.0 * check.tolerance, "%");
    case ToleranceKind::kAbsolute:
      return "+- " + WithUnit(check.tolerance, check.unit);
    case ToleranceKind::kMax:
      return "<= " + WithUnit(check.tolerance, check.unit);
    case ToleranceKind::kMin:
      return ">= " + WithUnit(check.tolerance, check.unit);
    case ToleranceKind::kPoles:
      return "+- " + WithUnit(100.0 * check.tolerance, "%") + " each";
    case ToleranceKind::kZoneIou:
      return "IoU >= " + WithUnit(check.tolerance, "");
    case ToleranceKind::kSha256:
      return "SHA-256 from " + Quoted(check.digest_from);
    case ToleranceKind::kLimits:
      if (!check.maximum) return ">= " + WithUnit(*check.minimum, check.unit);
      if (!check.minimum) return "<= " + WithUnit(*check.maximum, check.unit);
      return WithUnit(*check.minimum, check.unit) + " .. " + WithUnit(*check.maximum, check.unit);
  }
  return "";
}

}  // namespace valvemap::regress
