#include "export/reversal_lead.h"

#include <cmath>

namespace valvemap {

double ReversalLead_s(const vm_metering& metering, double slew_rate_m_per_s) {
  if (!(std::isfinite(slew_rate_m_per_s) && slew_rate_m_per_s > 0.0)) return 0.0;
  // Pressures that put the middle of each map's data drop across its edge (tank at 0).
  const vm_real in_dp = 0.5 * (metering.meter_in.domain.dp_min_Pa + metering.meter_in.domain.dp_max_Pa);
  const vm_real out_dp = 0.5 * (metering.meter_out.domain.dp_min_Pa + metering.meter_out.domain.dp_max_Pa);
  vm_real meter_in = 0, meter_out = 0;
  constexpr vm_status kUnusable = VM_STATUS_INVALID_ARGUMENT | VM_STATUS_NONFINITE_INPUT | VM_STATUS_DP_NONPOSITIVE;
  if ((vm_spool_opening_start(&metering, 1, in_dp, 0, 0, &meter_in) & kUnusable) != 0 ||
      (vm_spool_opening_start(&metering, 0, 0, out_dp, 0, &meter_out) & kUnusable) != 0) {
    return 0.0;
  }
  return 0.5 * (static_cast<double>(meter_in) - static_cast<double>(meter_out)) / slew_rate_m_per_s;
}

}  // namespace valvemap
