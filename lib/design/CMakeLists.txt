# Model-reference spool controller design (thesis Sec. 2.3): reference model, reduction,
# discretisation, spool-loop gain and the analysis at every corner plant (the controller-export acceptance).
valvemap_add_library(NAME design
  SOURCES controller_design.cc controller_document.cc controller_document_reader.cc step_response.cc
  DEPS valvemap::base valvemap::stage)

valvemap_add_test(NAME design_test
  SOURCES test/controller_design_test.cc
  DEPS valvemap::design valvemap::runtime)
