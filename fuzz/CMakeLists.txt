# libFuzzer harnesses of the readers (docs/testing.md, scripts/test --fuzz SECONDS), built only
# with -DVALVEMAP_FUZZ=ON and clang, in their own build directory (build-fuzz/). `cmake --build
# build-fuzz --target fuzzers` builds them and nothing else. A harness compiles the reader's own
# translation units rather than its stage library where that library would bring the fitters
# (Ceres, NLopt, OpenCV) along: the fuzz build stays a few dozen files.
add_custom_target(fuzzers)

# valvemap_add_fuzzer(NAME name [SOURCES reader sources ...] DEPS ...): fuzz_<name> from
# <name>_fuzzer.cc, seed corpus in fuzz/corpus/<name>/.
function(valvemap_add_fuzzer)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(fuzz_${ARG_NAME} ${ARG_NAME}_fuzzer.cc ${ARG_SOURCES})
  target_include_directories(fuzz_${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/lib ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${ARG_NAME} PRIVATE ${ARG_DEPS})
  target_compile_options(fuzz_${ARG_NAME} PRIVATE ${VALVEMAP_CXX_WARNINGS})
  target_link_options(fuzz_${ARG_NAME} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers fuzz_${ARG_NAME})
endfunction()

set(lib ${PROJECT_SOURCE_DIR}/lib)

# Rig CSV recordings (lib/log).
valvemap_add_fuzzer(NAME csv_reader DEPS valvemap::log)

# Recordings by content: CSV, MAT v4/v5/v7.3 (matio) and HDF5 (lib/log/recording_reader.h);
# MAT v4/v5 in-process, HDF5 and MAT v7.3 through this build's valvemap-read.
valvemap_add_fuzzer(NAME recording_bytes DEPS valvemap::log valvemap::log_formats)
add_dependencies(fuzz_recording_bytes valvemap-read)
target_compile_definitions(fuzz_recording_bytes PRIVATE VALVEMAP_READ_PROGRAM="$<TARGET_FILE:valvemap-read>")

# The regression manifest (lib/regress, TOML).
valvemap_add_fuzzer(NAME regress_manifest
  SOURCES ${lib}/regress/manifest.cc
  DEPS valvemap::base tomlplusplus::tomlplusplus)

# The virtual rig's description (lib/sim, valvemap/rig/1).
valvemap_add_fuzzer(NAME rig
  SOURCES ${lib}/sim/rig.cc
  DEPS valvemap::base valvemap::kinematics Eigen3::Eigen)

# The documents the export reads: valve map (lib/orifice), zone (lib/export's reader of
# valvemap/zone/1), controller and valve-plant corners (lib/design).
valvemap_add_fuzzer(NAME documents
  SOURCES ${lib}/orifice/orifice_model_file.cc ${lib}/orifice/metering_edge.cc
          ${lib}/export/runtime_parameters.cc ${lib}/export/reference_model_lag.cc
          ${lib}/design/controller_document_reader.cc ${lib}/stage/transfer_function.cc
  DEPS valvemap::base valvemap::log valvemap::runtime Eigen3::Eigen)

# The generated C header read back by the closed-loop proof (lib/proof).
valvemap_add_fuzzer(NAME header_reader
  SOURCES ${lib}/proof/header_reader.cc
  DEPS valvemap::base valvemap::runtime Eigen3::Eigen)
