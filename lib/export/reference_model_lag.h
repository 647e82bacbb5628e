// The lag of the spool controller's discrete reference model (thesis Sec. 2.3, Fig. 2.30): the
// feedforward controller's preview time (runtime/feedforward_controller.h preview_s).
#pragma once

#include "runtime/spool_controller.h"

namespace valvemap {

// Mean delay [s] of the reference model as vm_spool_controller_step runs it (x_ref(k) = C z(k),
// z(k+1) = A z(k) + B r(k), so the impulse response is h[j] = C A^(j-1) B for j >= 1):
//   T_p = T sum_j j h[j] / sum_j h[j] = T C (I - A)^-2 B / (C (I - A)^-1 B)
// the centroid of h, which is also the group delay at zero frequency: a slow command comes out
// as r(t - T_p) (phase -w T_p + O(w^3)). For a ZOH-discretised G(s) = a0 / (s^2 + a1 s + a0) it is
// a1 / a0 + T / 2 (the continuous centroid plus the hold's half period): 60.4 ms for the thesis's
// eq 2.39 reduction at T = 1 ms (1 / |dominant pole| = 54.3 ms of it).
// 0 when the model has no usable DC gain (I - A singular, C (I - A)^-1 B = 0) or the centroid
// is not positive: then there is no lag to preview.
double ReferenceModelLag_s(const vm_spool_controller& controller);

}  // namespace valvemap
