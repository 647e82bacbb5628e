// `sysid fit`: a process model (stage/process_model.h) or the ARX baseline (stage/arx_model.h)
// for any input/output record (step, chirp, random), fitted on an estimation part and judged by
// simulation on a validation part: the model runs from the record start (the estimation part
// is its run-in, as in the Sjöberg et al. protocol) and fit % and RMS are taken on the
// validation samples; or on separate validation records, each simulated from its own start on
// its own time base. A process model can be fitted to several records at once (shared dynamics,
// an offset per record: stage/process_fit.h). A separate validation record's offset is
// estimated on it with the dynamics held (the least-squares constant, the mean of measured less
// simulated), as MATLAB's compare estimates a validation record's initial condition; with
// offset off it is 0. ARX (stage/arx_model.h) fits one record.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "signal/residual_analysis.h"
#include "stage/arx_model.h"
#include "stage/fit_quality.h"
#include "stage/process_fit.h"
#include "stage/stage_record.h"

namespace valvemap {

struct InputOutputFitOptions {
  std::string model = "p1d";    // p1..p3[u][z][d] or arx:na,nb,nk
  std::optional<double> split;  // fraction of the record used for estimation, (0, 1)
  bool offset = true;           // output offset (process models) / constant term (ARX)

  // kUsage error on a bad model name or split.
  Expected<void> Validate() const;
};

// One record as fitted or validated: its samples, the simulated response and the fit.
struct RecordFit {
  ResponseRecord record;
  std::vector<double> simulated;
  FitQuality quality;
  std::optional<double> offset;  // process models: the record's output offset, unit of y
  // Process models with an uncertainty: the 95 % band of `simulated` (half width per sample, unit
  // of y; stage/response_fit.h). Empty for ARX and for undetermined fits.
  std::vector<double> half_width_95;
};

struct InputOutputFit {
  std::optional<ProcessFit> process;  // exactly one of these two
  std::optional<ArxModel> arx;
  std::size_t estimation_samples = 0;  // over every fitting record
  FitQuality estimation;               // simulation on the estimation samples, records concatenated
  std::vector<RecordFit> estimation_records;
  ResidualAnalysis residuals;            // of the estimation records: whiteness, input cross-correlation
  std::optional<FitQuality> validation;  // over every validation record concatenated
  std::string validation_source;         // "split 0.5 (samples 512..1023)" or the files
  std::size_t validation_samples = 0;
  std::vector<RecordFit> validation_records;  // the split's tail, or each validation record
};

// kBadInput from the fitters (flat, too short), when a split leaves fewer than 10 samples on
// either side, or when a record's input or output unit differs from the first record's; kUsage
// for a split of several records or ARX on several. Precondition: records not empty.
Expected<InputOutputFit> FitInputOutput(const std::vector<StageRecord>& records,
                                        const std::vector<StageRecord>& validation,
                                        const InputOutputFitOptions& options);

}  // namespace valvemap
