# Warnings every C++ target of the toolkit builds with.
set(VALVEMAP_CXX_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Linking: each of the ~50 test executables and the tools links the stage libraries with Ceres,
# OpenCV and HDF5; lld (Debian's lld, scripts/setup) links them several times faster than GNU ld.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld VALVEMAP_HAVE_LLD)
if(VALVEMAP_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

# valvemap_unity_build(target): the target's sources compiled a few at a time as one translation
# unit. Each file of a stage or command library includes the same heavy headers (Eigen, Ceres,
# nlohmann/json, CLI11) and emits the same inline functions of them; in batches of 5 they are
# parsed and optimised once per batch: the command libraries' files took 494 s of compiler time
# one by one (the 32 slowest of 36), their 8 batches 171 s; scripts/demo from a fresh clone went
# from 423 s to 266 s (docs/performance.md). Names at file scope (anonymous namespaces included)
# must therefore be unique within a library. The test executables keep one file per translation
# unit.
function(valvemap_unity_build target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
endfunction()

# valvemap_add_library(NAME stage SOURCES ... DEPS ...)
# One static library per pipeline stage, aliased valvemap::<stage>, headers included as
# "<stage>/<file>.h" from lib/.
function(valvemap_add_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_library(valvemap_${ARG_NAME} STATIC ${ARG_SOURCES})
  add_library(valvemap::${ARG_NAME} ALIAS valvemap_${ARG_NAME})
  target_include_directories(valvemap_${ARG_NAME} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
  target_link_libraries(valvemap_${ARG_NAME} PUBLIC ${ARG_DEPS})
  target_compile_options(valvemap_${ARG_NAME} PRIVATE ${VALVEMAP_CXX_WARNINGS})
  valvemap_unity_build(valvemap_${ARG_NAME})
endfunction()

# valvemap_add_test(NAME name SOURCES ... DEPS ... [LABELS ...])
# A GoogleTest executable registered with CTest. Tests run from the build directory with
# VALVEMAP_SOURCE_DIR (the checkout) defined; every file a test reads is inside it. Labels: the
# ones given (`slow`: over ~15 s in Release) plus `unit` for lib/<stage>/test and `command` for
# tests/ (the tools through their commands), so `ctest -L unit` or `ctest -LE slow` selects.
# Each test stops at 900 s (the slowest takes ~30 s in Release, a few times that under ASan).
function(valvemap_add_test)
  if(NOT VALVEMAP_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS;LABELS" ${ARGN})
  # The sanitizer build (VALVEMAP_SANITIZE, .ci/run's second pass) leaves the `slow` tests out:
  # whole-command runs of the virtual rig and of every recording format, 138.7 s of test time under
  # ASan, whose library code the unit tests, the command tests and the readers' fuzzers already
  # run there. The Release pass runs them.
  if(VALVEMAP_SANITIZE AND "slow" IN_LIST ARG_LABELS)
    return()
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_options(${ARG_NAME} PRIVATE ${VALVEMAP_CXX_WARNINGS})
  target_compile_definitions(${ARG_NAME} PRIVATE VALVEMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  if(CMAKE_CURRENT_SOURCE_DIR MATCHES "/tests$")
    list(APPEND ARG_LABELS command)
  else()
    list(APPEND ARG_LABELS unit)
  endif()
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 900)
  # MAT and HDF5 recordings are read by valvemap-read (lib/log/isolated_reader.h), which a test
  # executable does not have beside it: VALVEMAP_READ names the built one.
  if(NOT VALVEMAP_RUNTIME_ONLY)
    add_dependencies(${ARG_NAME} valvemap-read)
    set_tests_properties(${ARG_NAME} PROPERTIES ENVIRONMENT "VALVEMAP_READ=$<TARGET_FILE:valvemap-read>")
  endif()
endfunction()

# valvemap_add_benchmark(NAME name SOURCES ... DEPS ...)
function(valvemap_add_benchmark)
  if(NOT VALVEMAP_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${ARG_NAME} PRIVATE VALVEMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
