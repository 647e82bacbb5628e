#include "base/summary.h"

#include <array>
#include <utility>

#include "base/number_text.h"

namespace valvemap {
namespace {

constexpr std::array<std::pair<Termination, std::string_view>, 5> kNames{{
    {Termination::kConverged, "converged"},
    {Termination::kNoConvergence, "not_converged"},
    {Termination::kUnidentifiable, "unidentifiable"},
    {Termination::kNumericallyImpossible, "numerically_impossible"},
    {Termination::kFailed, "failed"},
}};

// The termination in words, for the brief report: "not_converged" reads "not converged".
std::string Words(Termination termination) {
  std::string text = ToString(termination);
  for (char& c : text) {
    if (c == '_') c = ' ';
  }
  return text;
}

}  // namespace

std::string ToString(Termination termination) {
  for (const auto& [value, name] : kNames) {
    if (value == termination) return std::string(name);
  }
  return "failed";  // unreachable: every enumerator is in kNames
}

std::optional<Termination> TerminationFromString(std::string_view text) {
  for (const auto& [value, name] : kNames) {
    if (name == text) return value;
  }
  return std::nullopt;
}

std::string Summary::BriefReport() const {
  std::string report = Words(termination);
  if (iterations) {
    report += " after " + std::to_string(*iterations) + (*iterations == 1 ? " iteration" : " iterations");
  }
  if (initial_cost && final_cost) {
    report += std::string(iterations ? "," : "") + " cost " + Printf("%.1e", *initial_cost) + " -> " +
              Printf("%.1e", *final_cost);
  } else if (final_cost) {
    report += std::string(iterations ? "," : "") + " cost " + Printf("%.1e", *final_cost);
  }
  if (!message.empty()) report += ": " + message;
  return report;
}

}  // namespace valvemap
