// Figures of a dynamic fit: measured and simulated output against time, one PNG per record
// (lib/plot), axes with units.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "signal/residual_analysis.h"
#include "stage/primary_step_fit.h"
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

// A step fit's figures (WriteFitFigures, with the fit's 95 % bands) followed by those of the
// runs not used for fitting, each named <stem>-validation; nothing when `directory` is empty.
Expected<void> WriteStepFitFigures(const std::string& directory, const std::string& prefix,
                                   const std::vector<ResponseRecord>& records, const ResponseFit& fit,
                                   const std::vector<ValidationRun>& validation, const OutputAxis& axis);

// Writes <directory>/<prefix>-residuals.png: the residuals' autocorrelation and the input-residual
// cross-correlation against lag, with the 99 % band of white noise (signal/residual_analysis.h);
// returns the path. The directory must exist (WriteFitFigures creates it).
Expected<std::string> WriteResidualFigure(const std::string& directory, const std::string& prefix,
                                          const ResidualAnalysis& residuals);

}  // namespace valvemap
