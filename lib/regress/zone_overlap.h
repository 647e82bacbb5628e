// How much two zones of confidence agree: intersection over union of their polygon sets, for
// the regression check iou_min (manifest.h). The zones' own geometry code decides membership
// (PolygonsContain, lib/zone/zone_shape.h); this file only counts.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "zone/bin_axis.h"
#include "zone/zone_shape.h"

namespace valvemap::regress {

// Sample points per axis of the IoU grid: a cell of the 8 x 8 .. 16 x 16 zone grids spans at
// least 16 samples, so the IoU of zones that differ by one cell is resolved to ~1 %.
inline constexpr int kIouSamplesPerAxis = 256;

// |A n B| / |A u B| of two zones, each the union of its polygons (SI, the zone's axes), measured
// by sampling an S x S grid of cell centres over the bounding box of both zones, spaced evenly in
// the axes' scales (log axes geometrically: the areas are those of the zone figure). Both empty:
// 1; one empty: 0. Precondition: samples_per_axis >= 1.
double ZoneIntersectionOverUnion(const std::vector<ZonePolygon>& a, const std::vector<ZonePolygon>& b,
                                 std::array<BinScale, 2> scales, int samples_per_axis = kIouSamplesPerAxis);

// A zone as the IoU check reads it from a valvemap/zone/1 document: "polygons" (SI) and the
// axes' scales from "bins". kBadInput naming `source` and the field when they are malformed.
struct ZoneOutline {
  std::vector<ZonePolygon> polygons;
  std::array<BinScale, 2> scales{BinScale::kLinear, BinScale::kLinear};
};
Expected<ZoneOutline> ReadZoneOutline(const nlohmann::json& document, const std::string& source);

// The part of a zone document the expected-zone file keeps: schema, axes, bins and polygons.
nlohmann::ordered_json ZoneOutlineDocument(const nlohmann::json& document);

}  // namespace valvemap::regress
