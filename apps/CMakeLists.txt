# The three tools. apps/ parse arguments, call one library function and print; all logic is in lib/.
# Each tool's subcommands are a library (valvemap_<tool>_commands) so tests can call Run... directly.
add_library(valvemap_cli STATIC common/cli.cc common/ingest_options.cc)
add_library(valvemap::cli ALIAS valvemap_cli)
target_include_directories(valvemap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(valvemap_cli PUBLIC valvemap::base valvemap::log CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_options(valvemap_cli PRIVATE ${VALVEMAP_CXX_WARNINGS})

# valvemap_add_tool(NAME tool COMMANDS src... DEPS ...)
function(valvemap_add_tool)
  cmake_parse_arguments(ARG "" "NAME" "COMMANDS;DEPS" ${ARGN})
  add_library(valvemap_${ARG_NAME}_commands STATIC ${ARG_COMMANDS})
  target_include_directories(valvemap_${ARG_NAME}_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(valvemap_${ARG_NAME}_commands PUBLIC valvemap::cli ${ARG_DEPS})
  target_compile_options(valvemap_${ARG_NAME}_commands PRIVATE ${VALVEMAP_CXX_WARNINGS})
  valvemap_unity_build(valvemap_${ARG_NAME}_commands)
  add_executable(${ARG_NAME} ${ARG_NAME}/main.cc)
  target_link_libraries(${ARG_NAME} PRIVATE valvemap_${ARG_NAME}_commands)
  add_dependencies(${ARG_NAME} valvemap-read)
  install(TARGETS ${ARG_NAME} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# The tools' MAT and HDF5 reading process (lib/log/isolated_reader.h), installed beside them; the
# only executable that links matio and libhdf5. Building a tool builds it.
add_executable(valvemap-read valvemap-read/main.cc)
target_link_libraries(valvemap-read PRIVATE valvemap::log_formats)
target_compile_options(valvemap-read PRIVATE ${VALVEMAP_CXX_WARNINGS})
install(TARGETS valvemap-read RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Tools and their subcommand files (one subcommand per file).
valvemap_add_tool(NAME valvemap
  COMMANDS valvemap/info_command.cc valvemap/zone_command.cc
           valvemap/fit_command.cc valvemap/predict_command.cc valvemap/invert_command.cc
           valvemap/export_command.cc valvemap/regress_command.cc valvemap/pipeline_command.cc
           valvemap/flow_source_options.cc valvemap/datasheet_command.cc
  DEPS valvemap::log valvemap::zone valvemap::orifice valvemap::orifice_figures valvemap::export valvemap::regress valvemap::pipeline
       valvemap::datasheet)

valvemap_add_tool(NAME valvesim
  COMMANDS valvesim/procedure_command.cc valvesim/static_flow_command.cc valvesim/low_flow_command.cc
           valvesim/primary_static_command.cc valvesim/primary_step_command.cc
           valvesim/primary_ramp_command.cc valvesim/main_step_command.cc valvesim/sinusoid_command.cc valvesim/kinematics_command.cc
           valvesim/flow_triangle_command.cc valvesim/pressure_gain_command.cc valvesim/internal_leakage_command.cc
           valvesim/freq_response_command.cc
           valvesim/fleet_command.cc valvesim/rig_command.cc valvesim/mrc_step_command.cc valvesim/lffc_command.cc
           valvesim/score_lffc_command.cc valvesim/score_step_command.cc
           valvesim/bundled_pipeline.cc
  DEPS valvemap::sim valvemap::proof valvemap::pipeline)
# The closed-loop commands' no-argument mode runs the checkout's bundled data/pipeline.toml.
target_compile_definitions(valvemap_valvesim_commands PRIVATE VALVEMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

valvemap_add_tool(NAME sysid
  COMMANDS sysid/sysid_common.cc sysid/static_command.cc sysid/step_command.cc sysid/fit_command.cc
           sysid/frf_command.cc sysid/design_command.cc sysid/kinematics_command.cc
  DEPS valvemap::stage valvemap::stage_figures valvemap::design valvemap::frf valvemap::kinematics_fit valvemap::orifice)
