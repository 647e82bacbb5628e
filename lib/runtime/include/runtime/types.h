/* valvemap runtime: the real type, status codes and the few libm functions the library uses.
 *
 * The runtime is embedded code (C99, also valid C++): no heap, no stdio, no global state, only
 * <math.h> and <stdint.h>. SI units everywhere: spool position in m, pressure in Pa, flow in
 * m^3/s, voltage in V, time in s, angles in rad.
 *
 * vm_real is double unless VM_REAL_FLOAT is defined when compiling the runtime and everything
 * that includes it (the CMake targets valvemap::runtime and valvemap::runtime_float do this).
 *
 * Every function returns a vm_status: 0 (VM_OK) when the result is exact in the sense documented
 * for the function, otherwise a bitwise OR of the VM_STATUS_* flags below. Outputs are ALWAYS
 * written with a finite, safe value, whatever the inputs (NaN, infinities, NULL parameters). */
#ifndef VM_RUNTIME_TYPES_H
#define VM_RUNTIME_TYPES_H

#include <math.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifdef VM_REAL_FLOAT
typedef float vm_real;
#define VM_SQRT sqrtf
#define VM_EXP expf
#define VM_SIN sinf
#define VM_COS cosf
/* Unit round-off of float, 2^-23. */
#define VM_REAL_EPSILON 1.1920928955078125e-7f
#else
typedef double vm_real;
#define VM_SQRT sqrt
#define VM_EXP exp
#define VM_SIN sin
#define VM_COS cos
/* Unit round-off of double, 2^-52. */
#define VM_REAL_EPSILON 2.220446049250313080847e-16
#endif

typedef int32_t vm_status;

#define VM_OK 0
/* A NULL pointer or a parameter struct that is not usable (non-finite or inconsistent values). */
#define VM_STATUS_INVALID_ARGUMENT 1
/* An input was NaN or infinite; the output is the documented safe value. */
#define VM_STATUS_NONFINITE_INPUT 2
/* The pressure drop across the metering edge was <= 0: no flow in the requested direction. */
#define VM_STATUS_DP_NONPOSITIVE 4
/* The operating point lies outside the data domain of the map or outside the zone of confidence. */
#define VM_STATUS_OUT_OF_ZONE 8
/* The result was clamped to the parameter range (e.g. a flow beyond what the spool can give). */
#define VM_STATUS_CLAMPED 16
/* The controller output was limited to its voltage range. */
#define VM_STATUS_SATURATED 32
/* The iterative solver used its worst-case iteration count without meeting its tolerance. */
#define VM_STATUS_NOT_CONVERGED 64

/* 1 when v is neither NaN nor infinite. */
static inline int vm_is_finite(vm_real v) { return isfinite(v) ? 1 : 0; }

/* v limited to [lo, hi]; NaN maps to lo. */
static inline vm_real vm_clamp(vm_real v, vm_real lo, vm_real hi) {
  if (!(v >= lo)) return lo;
  if (v > hi) return hi;
  return v;
}

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_TYPES_H */
