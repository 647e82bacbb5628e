/* valvemap runtime, everything: include this one header (the generated valve_params.h does). */
#ifndef VM_RUNTIME_RUNTIME_H
#define VM_RUNTIME_RUNTIME_H

#include "runtime/arm_kinematics.h"
#include "runtime/feedforward_controller.h"
#include "runtime/first_order_inverse.h"
#include "runtime/map_update.h"
#include "runtime/metering.h"
#include "runtime/spool_controller.h"
#include "runtime/steady_flow.h"
#include "runtime/types.h"
#include "runtime/valve_map.h"
#include "runtime/zone.h"

#endif /* VM_RUNTIME_RUNTIME_H */
