// sysid step FILE... --stage primary|main|valve [options]
//   primary: dP/V = K_p / (tau s + 1) (eq 2.19) jointly over all steps and supply pressures,
//            K_p = a Ps + b (eq 2.17) or free per run (--free-gain); --delay; mains (50/60 Hz)
//            removed first (--mains auto|50|60|off). Default columns --input v --output dp_pilot.
//            Document valvemap/primary-stage/1.
//   main:    m x'' + beta x' + k x = A_p dP (eq 2.34); input the measured dP (default column
//            dp_pilot) or the command voltage through --primary primary.json (default column v);
//            --fix m=0.2174 --fix k=3720; K_T(T) across temperatures (eq 2.28 form); stiction
//            from runs that do not move. Output column x. Document valvemap/main-stage/1.
//   valve:   the main-stage fit with voltage input through --primary, then the combined plant
//            (eq 2.36) and its corner plants (eqs 2.37-2.38) over --supply-range-pa and
//            --temperature-range-degc (default: the tested ranges). Or with no FILE, from
//            --primary and --main documents. Document valvemap/valve-plant/1.
// --validate FILE...: fit % on runs not used for fitting. Exit 1 when the fit % (over all fitted
// runs) is below --min-fit (default 80 %) or the solver did not converge.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"

namespace valvemap {

struct StepCommandOptions {
  std::vector<std::string> files;
  std::string stage = "primary";
  std::string input;  // default by stage
  std::string output;
  bool free_gain = false;
  bool delay = false;
  std::string mains;             // auto | 50 | 60 | off; default auto (primary), off (main)
  std::string gain_law_path;     // primary-stage document whose a, b are held (primary)
  std::string primary_path;      // primary-stage document (main with voltage input, valve)
  std::string main_path;         // main-stage document (valve without FILE)
  std::vector<std::string> fix;  // NAME=VALUE (SI)
  double pilot_area_m2 = 0.0;    // 0: the thesis's A_p
  double motion_threshold_m = 2e-5;
  std::vector<double> supply_range_Pa;  // MIN,MAX
  std::vector<double> temperature_range_degC;
  std::vector<double> corner_k_t;  // HIGH,LOW: K_T at the corners, overriding the fitted factor
  std::vector<std::string> validate;
  std::vector<std::string> travel;  // main: runs driven into the spool end stop (travel limit only)
  double min_fit_pct = 80.0;
  std::string plot_dir;
  cli::IngestOptions ingest;
  cli::OutputOptions output_options;
};

int RunStep(const StepCommandOptions& options, std::ostream& out);

}  // namespace valvemap
