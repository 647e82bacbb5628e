# Cross-stage tests: the tools' Run... functions (exit codes, pinned messages) and the pipeline
# end to end. Unit tests live beside each stage in lib/<stage>/test/.

valvemap_add_test(NAME info_command_test
  SOURCES info_command_test.cc
  DEPS valvemap_valvemap_commands)

valvemap_add_test(NAME valvesim_command_test
  SOURCES valvesim_command_test.cc
  DEPS valvemap_valvesim_commands)

valvemap_add_test(NAME sysid_command_test
  SOURCES sysid_command_test.cc
  DEPS valvemap_sysid_commands)

valvemap_add_test(NAME sysid_sim_test
  SOURCES sysid_sim_test.cc
  DEPS valvemap_sysid_commands valvemap::sim)

valvemap_add_test(NAME sysid_saturation_sim_test
  SOURCES sysid_saturation_sim_test.cc
  DEPS valvemap_sysid_commands valvemap::sim)

valvemap_add_test(NAME sysid_kinematics_sim_test
  SOURCES sysid_kinematics_sim_test.cc
  DEPS valvemap_sysid_commands valvemap::sim)

valvemap_add_test(NAME controller_artefacts_command_test
  SOURCES controller_artefacts_command_test.cc
  DEPS valvemap_sysid_commands valvemap_valvemap_commands valvemap::kinematics)

valvemap_add_test(NAME zone_command_test
  SOURCES zone_command_test.cc
  DEPS valvemap_valvemap_commands)

valvemap_add_test(NAME bundled_low_flow_map_test
  SOURCES bundled_low_flow_map_test.cc
  DEPS valvemap_valvemap_commands valvemap::regress valvemap::proof)

valvemap_add_test(NAME fit_command_test
  SOURCES fit_command_test.cc edge_displacement_fit_test.cc
  DEPS valvemap_valvemap_commands valvemap::sim)

# valvemap regress (the closed-loop and regression acceptance) runs the tools as child processes: they must be built, and the test
# finds them in the build's apps directory.
valvemap_add_test(NAME regress_command_test
  SOURCES regress_command_test.cc fleet_command_test.cc
  DEPS valvemap_valvemap_commands valvemap_valvesim_commands valvemap::log)
if(TARGET regress_command_test)
  add_dependencies(regress_command_test valvemap sysid valvesim)
  target_compile_definitions(regress_command_test PRIVATE VALVEMAP_TOOLS_DIR="$<TARGET_FILE_DIR:valvemap>")
endif()

valvemap_add_test(NAME closed_loop_command_test
  SOURCES closed_loop_command_test.cc
  DEPS valvemap_valvesim_commands valvemap::proof)

valvemap_add_test(NAME displacement_flow_sim_test
  SOURCES displacement_flow_sim_test.cc
  DEPS valvemap::orifice valvemap::sim
  LABELS slow)

# One data set written as CSV, MAT v5, MAT v7.3 and HDF5 in every layout (tests/support
# recording_files.h writes them with matio and the HDF5 C API).
valvemap_add_test(NAME recording_formats_test
  SOURCES recording_formats_test.cc
  DEPS valvemap_valvemap_commands valvemap_sysid_commands PkgConfig::MATIO hdf5::hdf5
  LABELS slow)

valvemap_add_test(NAME meter_out_fit_test
  SOURCES meter_out_fit_test.cc
  DEPS valvemap_valvemap_commands valvemap::sim
  LABELS slow)

# README.md, CONTRIBUTING.md and docs/*.md: links resolve inside the checkout and every tool command line of a
# ```sh block parses (the built tools run with --parse-only).
valvemap_add_test(NAME docs_test
  SOURCES docs_test.cc support/markdown_commands.cc
  DEPS valvemap::regress)
if(TARGET docs_test)
  add_dependencies(docs_test valvemap sysid valvesim)
  target_compile_definitions(docs_test PRIVATE VALVEMAP_TOOLS_DIR="$<TARGET_FILE_DIR:valvemap>")
endif()

valvemap_add_test(NAME datasheet_command_test
  SOURCES datasheet_command_test.cc
  DEPS valvemap_valvemap_commands valvemap::sim)
# sysid frf on the virtual rig's spool loop against its exact linearised response, and on the
# Linköping actuator.
valvemap_add_test(NAME frf_command_test
  SOURCES frf_command_test.cc
  DEPS valvemap_sysid_commands valvemap::sim valvemap::frf)
