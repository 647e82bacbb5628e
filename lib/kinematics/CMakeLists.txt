# Single-link arm kinematics (thesis Ch. 4, eqs 4.1-4.21), templated on the scalar.
valvemap_add_library(NAME kinematics
  SOURCES arm_kinematics.cc arm_document.cc
  DEPS valvemap::base)

# Their identification from the RVDT and the cylinder LVDT (Secs. 4.1-4.2): a fitter, so a
# target of its own (lib/sim links the kinematics, never a fitter).
valvemap_add_library(NAME kinematics_fit
  SOURCES arm_fit.cc arm_fit_document.cc
  DEPS valvemap::kinematics valvemap::signal valvemap::stage Eigen3::Eigen Ceres::ceres)

valvemap_add_test(NAME kinematics_test
  SOURCES test/arm_kinematics_test.cc test/arm_document_test.cc
  DEPS valvemap::kinematics)

valvemap_add_test(NAME kinematics_fit_test
  SOURCES test/arm_fit_test.cc
  DEPS valvemap::kinematics_fit valvemap::sim)
