# Signal processing between ingestion and the fits: steady windows, filters, delays, derivatives,
# and the reproducible noise source the virtual rig and the bootstrap draw from.
valvemap_add_library(NAME signal
  SOURCES steady_window.cc delay_estimate.cc
    mains_removal.cc step_features.cc centred_slope.cc identifiability.cc parameter_covariance.cc
    position_noise.cc velocity_window.cc velocity_estimate.cc motion_margins.cc noise_source.cc residual_analysis.cc
  DEPS valvemap::base Eigen3::Eigen)

valvemap_add_test(NAME signal_test
  SOURCES test/steady_window_test.cc test/delay_estimate_test.cc
          test/mains_removal_test.cc test/step_features_test.cc test/centred_slope_test.cc
          test/velocity_estimate_test.cc test/motion_margins_test.cc test/identifiability_test.cc
          test/parameter_covariance_test.cc test/noise_source_test.cc
          test/residual_analysis_test.cc
  DEPS valvemap::signal)
