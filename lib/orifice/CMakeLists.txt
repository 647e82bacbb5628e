# Valve maps: the modified orifice equation (eq 3.8), the classical orifice (eqs 3.1-3.2), their
# fits and the model document.
valvemap_add_library(NAME orifice
  SOURCES orifice_model_file.cc nelder_mead.cc spool_groups.cc flow_points.cc
          scaled_orifice_problem.cc curve_fit_route.cc flow_metrics.cc orifice_fit.cc
          orifice_bootstrap.cc map_uncertainty.cc
          fit_report.cc spool_from_flow.cc recording_prediction.cc
          piston_areas.cc displacement_flow.cc flow_source.cc metering_edge.cc edge_deadzone.cc
  DEPS valvemap::base valvemap::log valvemap::signal valvemap::runtime Ceres::ceres NLopt::nlopt Eigen3::Eigen)

# The fit's figures (fit_flow.png and the residual plots): drawing stays off the fitter's link line.
valvemap_add_library(NAME orifice_figures
  SOURCES fit_figures.cc
  DEPS valvemap::orifice valvemap::plot)

valvemap_add_test(NAME orifice_test
  SOURCES test/orifice_fit_test.cc test/orifice_fit_resolution_test.cc test/nelder_mead_test.cc
          test/map_uncertainty_test.cc
          test/flow_points_test.cc test/displacement_flow_test.cc test/displacement_flow_badinput_test.cc
          test/metering_edge_test.cc test/orifice_bootstrap_test.cc
  DEPS valvemap::orifice valvemap::sim)

# Monte Carlo calibration of the map's standard errors (200 fits).
valvemap_add_test(NAME orifice_uncertainty_test
  SOURCES test/orifice_fit_uncertainty_test.cc
  DEPS valvemap::orifice)
