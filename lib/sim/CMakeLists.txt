# The virtual rig (the virtual-rig acceptance): valve stages, physical flow law, lines, cylinder and arm, supply,
# instruments, and the thesis's procedures. Never links the fitters (ARCHITECTURE.md); takes the
# thesis's valve numbers from stage/thesis_parameters.h (header only, the one place they live).
valvemap_add_library(NAME sim
  SOURCES rig.cc spool_flow_law.cc valve_stages.cc transmission_line.cc
          cylinder_arm.cc instruments.cc rig_simulator.cc spool_controller.cc procedures.cc fleet_lot.cc
  DEPS valvemap::base valvemap::log valvemap::signal valvemap::kinematics Eigen3::Eigen nlohmann_json::nlohmann_json)

valvemap_add_test(NAME sim_test
  SOURCES test/rig_test.cc test/rig_badarg_test.cc test/spool_flow_law_test.cc
          test/valve_stages_test.cc test/rig_simulator_test.cc test/procedures_test.cc test/fleet_lot_test.cc
  DEPS valvemap::sim)
