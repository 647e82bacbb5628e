#include "zone/zone_options.h"

#include <charconv>

namespace valvemap {
namespace {

// A grid this fine has more cells than any recording fills; it guards the image size.
constexpr int kMaxGridCells = 500;

}  // namespace

std::string ToString(ZoneAxes axes) { return axes == ZoneAxes::kPressureFlow ? "dp,q" : "x,dp"; }

Expected<ZoneAxes> ZoneAxesFromString(const std::string& text) {
  if (text == "dp,q") return ZoneAxes::kPressureFlow;
  if (text == "x,dp") return ZoneAxes::kSpoolPressure;
  return UsageError("expected --axes dp,q or x,dp, got \"" + text + "\"");
}

std::string ToString(ZoneStatistic statistic) { return statistic == ZoneStatistic::kMean ? "mean" : "p95"; }

Expected<ZoneStatistic> ZoneStatisticFromString(const std::string& text) {
  if (text == "mean") return ZoneStatistic::kMean;
  if (text == "p95") return ZoneStatistic::kP95;
  return UsageError("expected --statistic mean or p95, got \"" + text + "\"");
}

Expected<void> ZoneOptions::Validate() const {
  if (!(threshold_percent > 0.0)) return UsageError("expected --threshold > 0 (percent)");
  if (grid_x < 2 || grid_y < 2 || grid_x > kMaxGridCells || grid_y > kMaxGridCells) {
    return UsageError("expected --grid NxM with 2 <= N, M <= " + std::to_string(kMaxGridCells));
  }
  if (min_count < 1) return UsageError("expected --min-count >= 1");
  if (min_part_cells < 1 || max_hole_cells < 0) {
    return UsageError("expected min_part_cells >= 1 and max_hole_cells >= 0");
  }
  if (!(max_delay_s > 0.0)) return UsageError("expected --max-delay > 0 s");
  return {};
}

Expected<void> ParseGrid(const std::string& text, ZoneOptions* options) {
  const std::size_t cross = text.find('x');
  const auto bad = [&] { return UsageError("expected --grid NxM (e.g. 20x20), got \"" + text + "\""); };
  if (cross == std::string::npos) return bad();
  int nx = 0;
  int ny = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [after_x, error_x] = std::from_chars(begin, begin + cross, nx);
  const auto [after_y, error_y] = std::from_chars(begin + cross + 1, end, ny);
  if (error_x != std::errc() || error_y != std::errc() || after_x != begin + cross || after_y != end) {
    return bad();
  }
  options->grid_x = nx;
  options->grid_y = ny;
  return {};
}

}  // namespace valvemap
