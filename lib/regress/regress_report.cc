#include "regress/regress_report.h"

#include <algorithm>
#include <array>
#include <sstream>

#include "base/json_document.h"
#include "base/number_text.h"
#include "base/sha256.h"

namespace valvemap::regress {
namespace {

using Json = nlohmann::ordered_json;

Json PolesJson(const std::vector<std::complex<double>>& poles) {
  Json array = Json::array();
  for (const auto& pole : poles) array.push_back(Json::array({pole.real(), pole.imag()}));
  return array;
}

std::string XmlEscaped(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&apos;";
        break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') {
          escaped += ' ';
        } else {
          escaped += c;
        }
    }
  }
  return escaped;
}

}  // namespace

std::string RegressionTable(const Manifest& manifest, const Shard& shard, const RegressionResult& run) {
  using Row = std::array<std::string, 6>;
  std::vector<Row> rows{{"case", "figure", "expected", "measured", "tolerance", "verdict"}};
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    const Case& c = *run.cases[i];
    const CaseResult& r = run.results[i];
    if (!r.steps_ok) {
      rows.push_back({c.name, "(steps)", "-", "-", "-", "FAIL"});
      continue;
    }
    for (std::size_t k = 0; k < c.checks.size(); ++k) {
      const CheckOutcome& o = r.outcomes[k];
      rows.push_back({c.name, c.checks[k].figure, FormatExpected(c.checks[k]), FormatMeasured(c.checks[k], o),
                      FormatTolerance(c.checks[k], o), o.pass ? "pass" : "FAIL"});
    }
  }
  std::array<std::size_t, 6> width{};
  for (const Row& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) width[k] = std::max(width[k], row[k].size());
  }
  std::ostringstream out;
  const int failed = run.failed();
  out << manifest.path << ": " << run.cases.size() << " of " << manifest.cases.size() << " cases (shard " << shard.index
      << "/" << shard.count << "), " << run.cases.size() - static_cast<std::size_t>(failed) << " passed, " << failed
      << " failed\n";
  for (const Row& row : rows) {
    std::string line;
    for (std::size_t k = 0; k < row.size(); ++k) {
      line += row[k];
      if (k + 1 < row.size()) line += std::string(width[k] - row[k].size() + 2, ' ');
    }
    out << line << "\n";
  }
  for (const CaseResult& r : run.results) {
    if (!r.pass()) out << "FAILED " << r.message << "\n";
  }
  return out.str();
}

Json RegressionDocument(const Manifest& manifest, const Shard& shard, const RegressionResult& run) {
  Json document;
  document["schema"] = SchemaName(kRegressKind, kRegressVersion);
  document["manifest"] = manifest.path;
  document["manifest_sha256"] = Sha256Hex(manifest.text);
  Json names = Json::array();
  for (const Case& c : manifest.cases) names.push_back(c.name);
  document["manifest_cases"] = std::move(names);
  document["shard"] = {{"index", shard.index}, {"count", shard.count}};
  document["cases_run"] = run.cases.size();
  document["passed"] = static_cast<int>(run.cases.size()) - run.failed();
  document["failed"] = run.failed();
  Json cases = Json::array();
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    const Case& c = *run.cases[i];
    const CaseResult& r = run.results[i];
    Json checks = Json::array();
    for (std::size_t k = 0; k < r.outcomes.size(); ++k) {
      const Check& check = c.checks[k];
      const CheckOutcome& o = r.outcomes[k];
      Json entry{{"figure", check.figure},
                 {"document", check.document},
                 {"pointer", check.pointer},
                 {"unit", check.unit},
                 {"tolerance_kind", ToString(check.kind)}};
      const bool no_tolerance = check.kind == ToleranceKind::kSha256 || check.kind == ToleranceKind::kLimits;
      entry["tolerance"] = no_tolerance ? Json() : Json(check.tolerance);
      switch (check.kind) {
        case ToleranceKind::kPoles:
          entry["expected"] = PolesJson(check.expected_poles);
          entry["measured"] = o.measured_available ? PolesJson(o.measured_poles) : Json();
          break;
        case ToleranceKind::kZoneIou:
          entry["expected"] = check.expected_text;
          entry["measured"] = o.measured_available ? Json(o.measured) : Json();
          break;
        case ToleranceKind::kSha256:
          entry["expected"] = check.expected_text;
          entry["measured"] = o.measured_available ? Json(o.measured_text) : Json();
          entry["sha256_from"] = check.digest_from;
          break;
        case ToleranceKind::kLimits:
          entry["expected"] = Json();
          entry["min"] = check.minimum ? Json(*check.minimum) : Json();
          entry["max"] = check.maximum ? Json(*check.maximum) : Json();
          entry["measured"] = o.measured_available ? Json(o.measured) : Json();
          break;
        default:
          entry["expected"] = check.expected;
          entry["measured"] = o.measured_available ? Json(o.measured) : Json();
      }
      if (check.kind == ToleranceKind::kSigma && o.measured_available) entry["sigma"] = o.sigma;
      entry["pass"] = o.pass;
      entry["message"] = o.message;
      checks.push_back(std::move(entry));
    }
    cases.push_back(Json{{"name", c.name},
                         {"description", c.description},
                         {"pass", r.pass()},
                         {"steps_ok", r.steps_ok},
                         {"message", r.message},
                         {"checks", std::move(checks)}});
  }
  document["cases"] = std::move(cases);
  return document;
}

std::string CaseList(const std::vector<const Case*>& cases) {
  std::string text;
  for (const Case* c : cases) {
    text += c->name + "\n";
    for (const Step& step : c->steps) {
      std::string line;
      for (const std::string& arg : step.args) line += (line.empty() ? "" : " ") + arg;
      if (!step.stdout_file.empty()) line += " > " + step.stdout_file;
      text += "  " + line + "\n";
    }
    for (const Check& check : c->checks) {
      const std::string where = check.pointer.empty() ? check.document : check.pointer + " in " + check.document;
      const std::string expected =
          check.kind == ToleranceKind::kLimits ? "" : "expected " + FormatExpected(check) + ", ";
      text +=
          "  check " + check.figure + ": " + where + ", " + expected + FormatTolerance(check, CheckOutcome{}) + "\n";
    }
  }
  return text;
}

std::string JUnitXml(const Manifest& manifest, const RegressionResult& run) {
  std::ostringstream xml;
  const std::string counts = "tests=\"" + std::to_string(run.cases.size()) + "\" failures=\"" +
                             std::to_string(run.failed()) + "\" errors=\"0\"";
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"valvemap regress\" " << counts << " time=\"" << Printf("%.3f", run.seconds) << "\">\n"
      << "  <testsuite name=\"" << XmlEscaped(manifest.path) << "\" " << counts << " skipped=\"0\" time=\""
      << Printf("%.3f", run.seconds) << "\">\n";
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    const CaseResult& r = run.results[i];
    xml << "    <testcase classname=\"regress\" name=\"" << XmlEscaped(r.name) << "\" time=\""
        << Printf("%.3f", r.seconds) << "\"";
    if (r.pass()) {
      xml << "/>\n";
      continue;
    }
    xml << ">\n      <failure type=\"" << (r.steps_ok ? "regression" : "step") << "\" message=\""
        << XmlEscaped(r.message) << "\">" << XmlEscaped(r.message) << "</failure>\n    </testcase>\n";
  }
  xml << "  </testsuite>\n</testsuites>\n";
  return xml.str();
}

}  // namespace valvemap::regress
