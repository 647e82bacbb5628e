# The controller artefacts (the controller-export acceptance): the generated C header for the runtime and its golden
# vectors, from the valve map, zone and controller documents.
valvemap_add_library(NAME export
  SOURCES map_adaptation.cc runtime_parameters.cc reference_model_lag.cc reversal_lead.cc c_header.cc golden_vectors.cc export_artifacts.cc
  DEPS valvemap::base valvemap::orifice valvemap::zone valvemap::design valvemap::stage
       valvemap::kinematics valvemap::runtime)

if(VALVEMAP_BUILD_TESTS)
  # The golden-vector test of the controller-export acceptance: export a header from known inputs, compile it with the
  # runtime as C99 and as C++, double and float, and run the golden vectors on each.
  add_executable(write_golden_fixture test/write_golden_fixture.cc)
  target_link_libraries(write_golden_fixture PRIVATE valvemap::export valvemap::kinematics)
  target_compile_options(write_golden_fixture PRIVATE ${VALVEMAP_CXX_WARNINGS})
  set(golden_dir ${CMAKE_CURRENT_BINARY_DIR}/golden)
  add_custom_command(
    OUTPUT ${golden_dir}/valve_params.h ${golden_dir}/golden.txt
    COMMAND ${CMAKE_COMMAND} -E make_directory ${golden_dir}
    COMMAND ${CMAKE_COMMAND} -E env SOURCE_DATE_EPOCH=0 $<TARGET_FILE:write_golden_fixture> ${golden_dir} valve
    DEPENDS write_golden_fixture
    COMMENT "Exporting the golden-vector header")
  add_custom_target(export_golden_header DEPENDS ${golden_dir}/valve_params.h)
  set(golden_variants
    "export_golden_c_test\;test/golden_check.c\;valvemap_runtime"
    "export_golden_c_float_test\;test/golden_check.c\;valvemap_runtime_float"
    "export_golden_cxx_test\;test/golden_check.cc\;valvemap_runtime_cxx"
    "export_golden_cxx_float_test\;test/golden_check.cc\;valvemap_runtime_cxx_float")
  foreach(variant IN LISTS golden_variants)
    list(GET variant 0 name)
    list(GET variant 1 source)
    list(GET variant 2 runtime)
    add_executable(${name} ${source})
    add_dependencies(${name} export_golden_header)
    target_include_directories(${name} PRIVATE ${golden_dir} ${CMAKE_CURRENT_SOURCE_DIR}/test)
    target_link_libraries(${name} PRIVATE ${runtime})
    target_compile_options(${name} PRIVATE -Wall -Wextra -Werror -pedantic)
    if(source MATCHES "\\.c$")
      set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    endif()
    add_test(NAME ${name} COMMAND ${name} ${golden_dir}/golden.txt)
    set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 900)
  endforeach()
endif()

valvemap_add_test(NAME export_test
  SOURCES test/runtime_parameters_test.cc test/reference_model_lag_test.cc test/reversal_lead_test.cc
          test/map_adaptation_test.cc
  DEPS valvemap::export)
