// Fitting a process model (stage/process_model.h) to one input/output record by output error
// (the model is simulated from the input: stage/response_fit.h).
// Start: a grid over a first-order time constant and dead time with the gain and offset solved by
// linear least squares, mapped onto the requested structure, then NLopt (derivative-free) and
// Ceres. Bounds: time constants in [ts/100, 100 x record length] (poles stay stable),
// 0 <= zeta <= 1 for the underdamped pair, 0 <= Td <= half the record.
#pragma once

#include "base/error.h"
#include "stage/process_model.h"
#include "stage/response_fit.h"

namespace valvemap {

struct ProcessFitOptions {
  bool offset = true;  // fit the output offset y0 (otherwise fixed at 0)
  int max_iterations = 200;
};

struct ProcessFit {
  ProcessModel model;
  ResponseFit fit;  // parameters in model.spec.ParameterNames() order
};

// kBadInput when the record is shorter than 10 samples, or its input or output is flat.
Expected<ProcessFit> FitProcessModel(const ResponseRecord& record, const ProcessModelSpec& spec,
                                     const ProcessFitOptions& options = {});

}  // namespace valvemap
