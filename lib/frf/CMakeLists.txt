# Frequency-response identification: the H1 estimate by Welch averaging (FFTW), the datasheet's
# -3 dB and -90 degree frequencies, a process model fitted in the frequency domain, the Bode
# figure and the valvemap/frf/1 document.
valvemap_add_library(NAME frf
  SOURCES welch_estimate.cc crossing_frequencies.cc frequency_fit.cc rate_limit.cc frf_analysis.cc model_figures.cc
  DEPS valvemap::base valvemap::signal valvemap::stage valvemap::plot Ceres::ceres PkgConfig::FFTW3)

valvemap_add_test(NAME frf_test
  SOURCES test/sopdt_recovery_test.cc test/frf_badarg_test.cc test/model_figures_test.cc
  DEPS valvemap::frf)
