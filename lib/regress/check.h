// One check of a regression case (manifest.h): read the measured figure from the document a step
// wrote, compare it with the expected value under the check's tolerance, and say so in words.
#pragma once

#include <complex>
#include <expected>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "regress/manifest.h"

namespace valvemap::regress {

struct CheckOutcome {
  bool pass = false;
  bool measured_available = false;                   // false: document missing or malformed (see message)
  double measured = 0.0;                             // the figure (kSigma .. kMin), the worst pole's relative
                                                     // error (kPoles) or the IoU (kZoneIou), in the check's unit
  double sigma = 0.0;                                // kSigma: the standard error read from the document
  std::vector<std::complex<double>> measured_poles;  // kPoles, rad/s, in order of magnitude
  std::string measured_text;                         // kSha256: the digest
  nlohmann::ordered_json measured_zone;              // kZoneIou: the measured zone's outline (--update;
                                                     // set also when the expected zone is unreadable)
  std::string message;                               // why it failed; empty when it passed
};

// The value at `pointer` in `document`: a JSON pointer (RFC 6901; "/" is the whole document) in
// which a segment "[key=value]" selects the element of an array whose member `key` is the
// string `value` (e.g. "/cases/[name=sine0.1Hz_5.17MPa]/mean_rsre_pct"), so checks do not depend
// on the order a tool lists its cases in. The error says what is missing, naming `file`.
std::expected<const nlohmann::json*, std::string> ResolvePointer(const nlohmann::json& document,
                                                                 const std::string& pointer, const std::string& file);

// Evaluates `check` on `document_text` (the file the check names, as read). kZoneIou compares
// with `expected_zone` (the expected zone document; nullptr: the check fails saying so). Never
// throws: a missing pointer, a non-number, NaN or malformed JSON is a failed check whose message
// says which (e.g. `figure "C4": /coefficients/C4 not found in model.json`).
CheckOutcome EvaluateCheck(const Check& check, std::string_view document_text, const nlohmann::json* expected_zone);

// Sorts poles by magnitude, keeping the order of equal ones (how measured and expected poles
// are matched).
void SortPolesByMagnitude(std::vector<std::complex<double>>& poles);

// The expected value, the measured value and the tolerance as the table prints them.
std::string FormatExpected(const Check& check);
std::string FormatMeasured(const Check& check, const CheckOutcome& outcome);
std::string FormatTolerance(const Check& check, const CheckOutcome& outcome);

// The shortest text that reads back as exactly `value` (std::to_chars), for --update.
std::string RoundTripNumber(double value);

}  // namespace valvemap::regress
