// Fitting a process model (stage/process_model.h) to one or several input/output records by
// output error (the model is simulated from each record's input on its own time base:
// stage/response_fit.h). Several records share the dynamics (gain, time constants, zero, dead
// time) and each has its own output offset, as MATLAB's merged iddata experiments; each record
// starts at rest at its first input sample (ResponseRecord::rest_input), so its offset is its
// initial level less the gain times that input.
// Start: a grid over a first-order time constant and dead time (and, for an underdamped pair, over
// its Tw and zeta at that dead time) with the gain and offset solved by
// linear least squares over every record (one gain, an offset each; the grid from the first
// record's time base), mapped onto the requested structure, then NLopt (derivative-free) and Ceres. Bounds: time
// constants in [shortest ts/100, 100 x longest record] (poles stay stable), 0 <= zeta <= 1 for
// the underdamped pair, 0 <= Td <= half the shortest record.
#pragma once

#include "base/error.h"
#include "stage/process_model.h"
#include "stage/response_fit.h"

namespace valvemap {

struct ProcessFitOptions {
  bool offset = true;  // fit the output offset y0 (otherwise fixed at 0)
  int max_iterations = 200;
  bool initial_state = false;  // estimate each record's initial state (ResponseFitOptions)
  // kUsage error naming the bad field.
  Expected<void> Validate() const;
};

struct ProcessFit {
  ProcessModel model;  // the shared dynamics with the first record's offset
  // Parameters in model.spec.ParameterNames() order (the offset is the first record's), then
  // the offsets of the second and later records; per_run and simulated per record.
  ResponseFit fit;
  std::vector<double> offsets;  // per record, unit of y
};

// The offset parameter's name for record `run` (0-based): "offset", then "offset_2", ...
std::string OffsetName(std::size_t run);

// kBadInput when a record is shorter than 10 samples, or its input or output is flat; the
// message names the record; kUsage for invalid options. Precondition: records not empty.
Expected<ProcessFit> FitProcessModel(const std::vector<ResponseRecord>& records, const ProcessModelSpec& spec,
                                     const ProcessFitOptions& options = {});

}  // namespace valvemap
