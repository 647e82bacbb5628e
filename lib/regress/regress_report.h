// What `valvemap regress` prints and writes: the pass/fail table (stdout), the result document
// (--json, -o) and JUnit XML for CI servers (--junit).
//
// The document, schema valvemap/regress/1 (provenance added by the command):
//   "manifest": "data/regress.toml", "manifest_sha256" (of the manifest's text),
//   "manifest_cases": [every case of the manifest, templates expanded, in manifest order,
//                      whatever the shard], "shard": {"index": 0, "count": 1},
//   "cases_run": 8, "passed": 8, "failed": 0,
//   "cases": [{"name", "description", "pass", "steps_ok", "message" ("" when it passed),
//              "checks": [{"figure", "document", "pointer", "unit", "tolerance_kind" (the TOML
//                          key: sigma, rel, abs, max, min, poles_rel, iou_min, sha256_from),
//                          "tolerance" (k, fraction, bound in `unit`, IoU; null for sha256),
//                          "expected" (number in `unit`, poles [[re, im]] in rad/s, the expected
//                          zone's file, or the digest; null for limits, which give
//                          "min" and "max" in `unit`, null when absent; sha256 checks give
//                          "sha256_from"), "measured" (same form; the IoU for
//                          iou_min; null when it could not be read), "sigma" (sigma checks: the
//                          standard error in `unit`), "pass", "message"}]}]
// No time is in the table or the document (they are byte-for-byte reproducible); the JUnit file
// carries the cases' wall times, which CI servers display.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "regress/regression.h"

namespace valvemap::regress {

inline constexpr const char* kRegressKind = "regress";
inline constexpr int kRegressVersion = 1;

// Columns case, figure, expected, measured, tolerance, verdict (every number with its unit),
// then one line per failed case with its message.
std::string RegressionTable(const Manifest& manifest, const Shard& shard, const RegressionResult& run);

// The document above, without provenance.
nlohmann::ordered_json RegressionDocument(const Manifest& manifest, const Shard& shard, const RegressionResult& run);

// `--list`: per case its name, then indented its steps (placeholders {data} and {work} kept,
// templates' {name} and {path} expanded, "> FILE" last) and its checks, e.g.
//   SN-0001
//     valvemap fit /lot/valves/SN-0001/static-flow_*.csv -o map.json
//     check deadband: /deadzone/opening_m in map.json, 0.00125 m .. 0.00135 m
std::string CaseList(const std::vector<const Case*>& cases);

// JUnit XML: one <testsuite> named after the manifest, one <testcase> per case run (classname
// "regress"), a <failure> with the case's message (naming the step or the figures) for each
// failed case; counts and times (s) on the suite.
std::string JUnitXml(const Manifest& manifest, const RegressionResult& run);

}  // namespace valvemap::regress
