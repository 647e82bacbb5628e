# Single-link arm kinematics (thesis Ch. 4, eqs 4.1-4.21), templated on the scalar.
valvemap_add_library(NAME kinematics
  SOURCES arm_kinematics.cc
  DEPS valvemap::base)

valvemap_add_test(NAME kinematics_test
  SOURCES test/arm_kinematics_test.cc test/arm_document_test.cc
  DEPS valvemap::kinematics)
