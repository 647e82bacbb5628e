// `sysid fit`: a process model (stage/process_model.h) or the ARX baseline (stage/arx_model.h)
// for any input/output record (step, chirp, random), fitted on an estimation part and judged by
// simulation on a validation part: the model runs from the record start (the estimation part
// is its run-in, as in the Sjöberg et al. protocol) and fit % and RMS are taken on the
// validation samples; or on a separate validation record, simulated from its own start.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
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

struct InputOutputFit {
  std::optional<ProcessFit> process;  // exactly one of these two
  std::optional<ArxModel> arx;
  std::size_t estimation_samples = 0;
  FitQuality estimation;              // simulation on the estimation samples
  std::optional<FitQuality> validation;
  std::string validation_source;      // "split 0.5 (samples 512..1023)" or the file
  std::size_t validation_samples = 0;
  ResponseRecord estimation_record;   // what was fitted, with its simulated response
  std::vector<double> estimation_simulated;
  std::optional<ResponseRecord> validation_record;  // the validation samples and the simulation
  std::vector<double> validation_simulated;
};

// kBadInput from the fitters (flat, too short), or when a split leaves fewer than 10 samples on
// either side.
Expected<InputOutputFit> FitInputOutput(const StageRecord& record, const std::optional<StageRecord>& validation,
                                        const InputOutputFitOptions& options);

}  // namespace valvemap
