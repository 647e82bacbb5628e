#include "regress/manifest_update.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "base/json_document.h"
#include "base/number_text.h"

namespace valvemap::regress {
namespace {

std::string PolesText(const std::vector<std::complex<double>>& poles) {
  std::string text = "[";
  for (std::size_t i = 0; i < poles.size(); ++i) {
    text += (i ? ", [" : "[") + RoundTripNumber(poles[i].real()) + ", " + RoundTripNumber(poles[i].imag()) + "]";
  }
  return text + "]";
}

// True when the measured value equals the expected one (whatever digits the manifest has).
bool SameValue(const Check& check, const CheckOutcome& outcome) {
  switch (check.kind) {
    case ToleranceKind::kPoles: {
      std::vector<std::complex<double>> expected = check.expected_poles;
      SortPolesByMagnitude(expected);
      return expected == outcome.measured_poles;
    }
    case ToleranceKind::kSha256:
      return check.expected_text == outcome.measured_text;
    default:
      return check.expected == outcome.measured;
  }
}

std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::size_t ByteOffset(std::string_view text, SourcePosition position) {
  std::size_t at = 0;
  for (long line = 1; line < position.line; ++line) {
    const std::size_t newline = text.find('\n', at);
    if (newline == std::string_view::npos) return text.size();
    at = newline + 1;
  }
  for (long column = 1; column < position.column && at < text.size() && text[at] != '\n'; ++column) {
    ++at;  // past the lead byte, then past the continuation bytes 10xxxxxx
    while (at < text.size() && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80) ++at;
  }
  return at;
}

ManifestUpdate UpdateExpectations(const Manifest& manifest, const RegressionResult& run) {
  ManifestUpdate update;
  std::vector<std::tuple<std::size_t, std::size_t, std::string>> splices;  // begin, end, text
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    const Case& c = *run.cases[i];
    const CaseResult& r = run.results[i];
    if (!r.steps_ok) {
      update.skipped.push_back(r.message);
      continue;
    }
    for (std::size_t k = 0; k < c.checks.size(); ++k) {
      const Check& check = c.checks[k];
      const CheckOutcome& o = r.outcomes[k];
      if (check.kind == ToleranceKind::kLimits) continue;  // acceptance limits, no expected value
      const std::string label = c.name + " / " + check.figure + ": ";
      if (check.kind == ToleranceKind::kZoneIou && !o.measured_zone.is_null()) {
        const std::string path = (std::filesystem::path(manifest.directory) / check.expected_text).string();
        Expected<std::string> text = SerializeDocument(o.measured_zone);
        if (!text) {
          update.skipped.push_back(label + text.error().message);
        } else if (*text != FileText(path)) {
          update.files.emplace_back(path, *text);
          update.changes.push_back(label + check.expected_text + " rewritten (IoU was " +
                                   (o.measured_available ? WithUnit(o.measured, "") : std::string("-")) + ")");
        }
        continue;
      }
      if (!o.measured_available) {
        update.skipped.push_back(o.message);
        continue;
      }
      if (SameValue(check, o)) continue;
      // The diff shows both values in full (a change may hide beyond the table's 6 digits).
      std::string replacement;
      std::string change;
      switch (check.kind) {
        case ToleranceKind::kPoles:
          replacement = PolesText(o.measured_poles);
          change = FormatExpected(check) + " -> " + FormatMeasured(check, o);
          break;
        case ToleranceKind::kSha256:
          replacement = "\"" + o.measured_text + "\"";
          change = check.expected_text + " -> " + o.measured_text;
          break;
        default:
          replacement = RoundTripNumber(o.measured);
          change = WithUnit(check.expected, check.unit) + " -> " + WithUnit(o.measured, check.unit) + " (" +
                   RoundTripNumber(check.expected) + " -> " + replacement + ")";
      }
      const std::size_t begin = ByteOffset(manifest.text, check.expected_range.begin);
      const std::size_t end = ByteOffset(manifest.text, check.expected_range.end);
      splices.emplace_back(begin, end, replacement);
      update.changes.push_back(label + change);
    }
  }
  update.text = manifest.text;
  std::sort(splices.begin(), splices.end(),
            [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  for (const auto& [begin, end, text] : splices) update.text.replace(begin, end - begin, text);
  return update;
}

}  // namespace valvemap::regress
