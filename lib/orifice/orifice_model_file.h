// The valve-map document, schema "valvemap/orifice-model/1", written by `valvemap fit` and read
// by predict, invert, zone and export. Fields (SI, units in the names):
//   "schema": "valvemap/orifice-model/1"
//   "equation": "modified turbulent orifice, thesis eq 3.8"
//   "coefficients": {"C1": ..., "C6": ...}   x m, dP Pa, Q m^3/s (modified_orifice.h for units)
//   "branch": "positive" | "negative" | "mirrored"
//   "domain": {"x_min_m", "x_max_m", "dp_min_Pa", "dp_max_Pa", "q_min_m3_per_s", "q_max_m3_per_s"}
//   "fixed": {"C3": ...}, "removed": ["C2", "C3"]  coefficients held by --fix / removed by a
//                                             reduced fit (0 in "coefficients"); only when any
//   "stderr": {"C1": ...}                     standard errors, same units (absent if unidentifiable)
//   "covariance": [[...6...] x6]              C1..C6 order, SI
//   "fit": {...}, "baselines": {...}          metrics (fit_report.h documents them)
//   "flow_source": {"kind": "meter" | "displacement", ...}   orifice/flow_source.h
//   "provenance": {...}                       base/provenance.h
// ReadOrificeModel needs only schema, coefficients, branch and domain.
#pragma once

#include <Eigen/Core>
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "base/error.h"
#include "orifice/metering_edge.h"
#include "orifice/modified_orifice.h"

namespace valvemap {

inline constexpr const char* kOrificeModelKind = "orifice-model";
inline constexpr int kOrificeModelVersion = 1;

// "positive" | "negative" | "mirrored" and back; FromString is a kBadInput error otherwise.
std::string ToString(OrificeBranch branch);
Expected<OrificeBranch> OrificeBranchFromString(const std::string& text);

struct OrificeModelFile {
  ModifiedOrifice model;            // coefficients, domain, branch
  nlohmann::ordered_json document;  // the whole document as read (fit, baselines, stderr, ...)
};

// Reads and validates a model document: schema, six finite coefficients, a known branch, a
// finite domain with min <= max. kBadInput error "path: expected ..." otherwise.
Expected<OrificeModelFile> ReadOrificeModel(const std::string& path);

// The metering edge the map was fitted on (valvemap fit --edge: the document's "edge"."name"),
// nothing for a map of the dp column. kBadInput "path: edge: expected edge PA, AT, PB or BT,
// found ..." for an unknown name. Zone and predict read the recordings on that edge, as fitted.
Expected<std::optional<MeteringEdge>> ModelEdge(const OrificeModelFile& model, const std::string& path);

// The coefficients' covariance (the document's "covariance", C1..C6 order, SI), nothing when the
// document has none (an undetermined fit writes null). kBadInput "path: covariance: expected ..."
// when it is not a symmetric 6 x 6 array of finite numbers with a non-negative diagonal.
Expected<std::optional<Eigen::Matrix<double, 6, 6>>> ModelCovariance(const OrificeModelFile& model,
                                                                     const std::string& path);

// The same checks on a parsed document (schema already checked: ParseDocument); `source` names
// it in messages.
Expected<OrificeModelFile> OrificeModelFromDocument(nlohmann::ordered_json document, const std::string& source);

// Six coefficients as {"C1": ..., "C6": ...} (SI).
nlohmann::ordered_json CoefficientsJson(const std::array<double, 6>& c);

// The "coefficients", "branch" and "domain" members of the document (schema first), for a
// writer to extend with fit, baselines, stderr, covariance and provenance.
nlohmann::ordered_json OrificeModelDocument(const ModifiedOrifice& model);

}  // namespace valvemap
