// sysid kinematics RUN... [-o arm.json] [--plot DIR]
// Recordings of the arm moving over its range (RVDT angle theta, cylinder LVDT cyl) -> the arm's
// geometry of eqs 4.1-4.21 (l_BC, l_AC, the LVDT zero, the angle offset theta - theta*), what the
// data determine of it, and the velocity check of Fig. 4.6 (eq 4.21 from the differentiated
// angle against the differentiated LVDT, fit %). lib/kinematics/arm_fit.h does the work.
// Document valvemap/arm/1 (lib/kinematics/arm_document.h). Exit 1 when the fit did not converge
// or the velocity fit % is below --min-fit.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"

namespace valvemap {

struct KinematicsFitCommandOptions {
  std::vector<std::string> files;
  std::string theta = "theta";
  std::string cylinder = "cyl";
  std::string longer_link = "ac";  // ac | bc
  double determined_pct = 1.0;
  std::vector<double> range_deg;  // empty: the recorded extremes
  int slope_half_window = 10;
  double min_fit_pct = 80.0;
  std::optional<double> piston_area_m2, rod_area_m2;
  std::string plot_dir;
  cli::IngestOptions ingest;
  cli::OutputOptions output_options;
};

int RunKinematicsFit(const KinematicsFitCommandOptions& options, std::ostream& out);

}  // namespace valvemap
