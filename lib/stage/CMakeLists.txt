# Primary and main stage models of the two-stage valve, the combined plant and its corner
# plants, LTI simulation by exact discretisation, and the fitters beside them (the sysid acceptance).
valvemap_add_library(NAME stage
  SOURCES
    transfer_function.cc lti_simulation.cc fit_quality.cc response_fit.cc
    primary_stage.cc temperature_factor.cc main_stage.cc valve_plant.cc
    process_model.cc process_fit.cc arx_model.cc stage_record.cc
    gain_law.cc primary_static_fit.cc primary_step_fit.cc main_step_fit.cc stage_documents.cc
    saturation_estimate.cc stage_table_format.cc stage_report.cc
    input_output_fit.cc
  DEPS valvemap::base valvemap::log valvemap::signal Eigen3::Eigen Ceres::ceres NLopt::nlopt)

# The fits' figures (response, residuals and their 95 % band): drawing stays off the fitters' link line.
valvemap_add_library(NAME stage_figures
  SOURCES fit_figures.cc
  DEPS valvemap::stage valvemap::plot)

valvemap_add_test(NAME stage_test
  SOURCES test/lti_simulation_test.cc test/thesis_figures_test.cc test/primary_fit_test.cc
          test/main_step_fit_test.cc test/process_fit_test.cc test/response_fit_identifiability_test.cc
          test/step_options_test.cc
          test/response_fit_summary_test.cc
  DEPS valvemap::stage)

# Monte Carlo calibration of the stage fits' standard errors (200 fits per case).
valvemap_add_test(NAME stage_uncertainty_test
  SOURCES test/gain_law_uncertainty_test.cc test/main_step_uncertainty_test.cc test/process_fit_uncertainty_test.cc
  DEPS valvemap::stage)
