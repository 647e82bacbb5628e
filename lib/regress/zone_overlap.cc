#include "regress/zone_overlap.h"

#include <algorithm>
#include <limits>

namespace valvemap::regress {

double ZoneIntersectionOverUnion(const std::vector<ZonePolygon>& a, const std::vector<ZonePolygon>& b,
                                 std::array<BinScale, 2> scales, int samples_per_axis) {
  VALVEMAP_CHECK(samples_per_axis >= 1);
  if (a.empty() && b.empty()) return 1.0;
  if (a.empty() || b.empty()) return 0.0;
  std::array<double, 2> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::array<double, 2> hi{-lo[0], -lo[1]};
  for (const auto* zone : {&a, &b}) {
    for (const ZonePolygon& polygon : *zone) {
      for (const auto& vertex : polygon) {
        for (int k = 0; k < 2; ++k) {
          lo[k] = std::min(lo[k], vertex[k]);
          hi[k] = std::max(hi[k], vertex[k]);
        }
      }
    }
  }
  // One-cell bin axes over the box: FromGrid spaces the samples as the scale says.
  std::array<BinAxis, 2> axes;
  for (int k = 0; k < 2; ++k) {
    const bool log = scales[k] == BinScale::kLog && lo[k] > 0.0;
    axes[k] = BinAxis{{lo[k], hi[k]}, log ? BinScale::kLog : BinScale::kLinear};
  }
  long both = 0;
  long either = 0;
  const double step = 1.0 / samples_per_axis;
  for (int j = 0; j < samples_per_axis; ++j) {
    const double y = axes[1].FromGrid((j + 0.5) * step);
    for (int i = 0; i < samples_per_axis; ++i) {
      const std::array<double, 2> point{axes[0].FromGrid((i + 0.5) * step), y};
      const bool in_a = PolygonsContain(a, point);
      const bool in_b = PolygonsContain(b, point);
      both += in_a && in_b;
      either += in_a || in_b;
    }
  }
  return either == 0 ? 1.0 : static_cast<double>(both) / static_cast<double>(either);
}

Expected<ZoneOutline> ReadZoneOutline(const nlohmann::json& document, const std::string& source) {
  ZoneOutline outline;
  const auto polygons = document.find("polygons");
  if (polygons == document.end() || !polygons->is_array()) {
    return BadInput(source + ": polygons: expected an array of polygons (a valvemap/zone/1 document)");
  }
  for (std::size_t i = 0; i < polygons->size(); ++i) {
    const nlohmann::json& ring = (*polygons)[i];
    const std::string field = source + ": polygons/" + std::to_string(i);
    if (!ring.is_array() || ring.size() < 3) return BadInput(field + ": expected at least 3 vertices");
    ZonePolygon polygon;
    for (const nlohmann::json& vertex : ring) {
      if (!vertex.is_array() || vertex.size() != 2 || !vertex[0].is_number() || !vertex[1].is_number()) {
        return BadInput(field + ": expected vertices as [a, b] numbers");
      }
      polygon.push_back({vertex[0].get<double>(), vertex[1].get<double>()});
    }
    outline.polygons.push_back(std::move(polygon));
  }
  const auto bins = document.find("bins");
  if (bins != document.end() && bins->is_array() && bins->size() == 2) {
    for (int k = 0; k < 2; ++k) {
      const nlohmann::json& bin = (*bins)[static_cast<std::size_t>(k)];
      if (bin.is_object() && bin.value("scale", "") == "log") outline.scales[k] = BinScale::kLog;
    }
  }
  return outline;
}

nlohmann::ordered_json ZoneOutlineDocument(const nlohmann::json& document) {
  nlohmann::ordered_json outline;
  for (const char* key : {"schema", "axes", "bins", "polygons"}) {
    if (document.contains(key)) outline[key] = document[key];
  }
  return outline;
}

}  // namespace valvemap::regress
