// Figures of a dynamic fit: measured and simulated output against time, one PNG per record
// (lib/plot), axes with units.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "signal/residual_analysis.h"
#include "stage/response_fit.h"

namespace valvemap {

struct OutputAxis {
  std::string name;          // "spool position x"
  std::string unit;          // printed unit, "mm"
  double unit_per_si = 1.0;  // 1e3 for m -> mm
};

// Writes <directory>/<prefix>-<record stem>.png for every record (creating the directory);
// returns the paths. `simulated[i]` is the model response for records[i], drawn between the
// bounds of its 95 % confidence band where `half_width_95[i]` holds one (empty: no band; the
// vector may be shorter than the records). kBadInput when the directory cannot be created or
// written.
Expected<std::vector<std::string>> WriteFitFigures(const std::string& directory, const std::string& prefix,
                                                   const std::vector<ResponseRecord>& records,
                                                   const std::vector<std::vector<double>>& simulated,
                                                   const OutputAxis& axis,
                                                   const std::vector<std::vector<double>>& half_width_95 = {});

// Writes <directory>/<prefix>-residuals.png: the residuals' autocorrelation and the input-residual
// cross-correlation against lag, with the 99 % band of white noise (signal/residual_analysis.h);
// returns the path. The directory must exist (WriteFitFigures creates it).
Expected<std::string> WriteResidualFigure(const std::string& directory, const std::string& prefix,
                                          const ResidualAnalysis& residuals);

}  // namespace valvemap
