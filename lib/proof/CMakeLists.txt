# Closed-loop proof (the closed-loop and regression acceptance): the runtime's controllers, built from the exported documents, in
# the loop on the virtual rig; the thesis's spool-step and LFFC test matrices, tables and figures.
valvemap_add_library(NAME proof
  SOURCES step_metrics.cc loop_parameters.cc mrc_step.cc lffc_score.cc lffc_run.cc lffc_drift.cc
          online_map_adaptation.cc proof_report.cc
          recorded_run_scores.cc
          header_reader.cc
  DEPS valvemap::base valvemap::log valvemap::signal valvemap::sim valvemap::runtime valvemap::export valvemap::kinematics valvemap::plot
       valvemap::stage valvemap::design valvemap::orifice)

valvemap_add_test(NAME proof_test
  SOURCES test/step_metrics_test.cc test/mrc_step_test.cc test/lffc_score_test.cc test/lffc_run_test.cc
          test/header_reader_test.cc test/header_arm_test.cc test/lffc_drift_test.cc
  DEPS valvemap::proof valvemap::kinematics_fit)
