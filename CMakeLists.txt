cmake_minimum_required(VERSION 3.25)
project(valvemap VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Electrohydraulic valve characterisation and system identification")

# C++23 for std::expected (g++ 12 has it in C++23 mode); the runtime is C99 (lib/runtime).
set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VALVEMAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VALVEMAP_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" OFF)
option(VALVEMAP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(VALVEMAP_RUNTIME_ONLY "Configure only the C99 runtime (no third-party packages)" OFF)

if(VALVEMAP_SANITIZE)
  # -O1 (after the build type's -O3, so it wins): the sanitizers' recommended level, and half the
  # compile time of -O3 on the Ceres-heavy files, which is most of CI's sanitizer pass.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

option(VALVEMAP_FUZZ "Build the libFuzzer harnesses of the readers in fuzz/ (clang only)" OFF)
if(VALVEMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VALVEMAP_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++-16")
  endif()
  # libstdc++ 12 offers std::expected only when __cpp_concepts >= 202002L; clang 16 implements
  # what <expected> needs (conditionally trivial special members, P0848) but still reports
  # 201907L, so the fuzz build states the level the header checks for.
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-Wno-builtin-macro-redefined;-U__cpp_concepts;-D__cpp_concepts=202002L>")
  # Every library the harnesses compile carries coverage and the sanitizers; -O1 as for
  # VALVEMAP_SANITIZE, -g for the stack traces of a finding.
  add_compile_options(-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/ValvemapHelpers.cmake)

if(VALVEMAP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# The runtime configures with no third-party package at all (STYLE.md, CMake).
add_subdirectory(lib/runtime)

if(NOT VALVEMAP_RUNTIME_ONLY)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(Ceres 2.1 REQUIRED)
  find_package(NLopt REQUIRED)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(OpenSSL REQUIRED COMPONENTS Crypto)
  find_package(tomlplusplus 3 REQUIRED)  # lib/regress: the regression manifest (TOML)
  # lib/log: MATLAB MAT-files (matio, which reads v7.3 through HDF5) and HDF5 recordings.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)  # lib/plot: PNG files
  pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
  pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # lib/frf: the Welch spectra
  find_package(HDF5 REQUIRED COMPONENTS C)
  find_package(ZLIB REQUIRED)  # lib/log: inflates MAT v5 compressed elements to check their layout
  if(VALVEMAP_BUILD_TESTS)
    find_package(LibXml2 REQUIRED)  # tests of lib/regress: the JUnit XML is well-formed
  endif()
  if(VALVEMAP_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
  endif()

  # Pipeline stages, in the direction data flows (ARCHITECTURE.md).
  foreach(stage IN ITEMS base log signal plot orifice stage frf datasheet kinematics zone design export sim proof report regress pipeline)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lib/${stage}/CMakeLists.txt)
      add_subdirectory(lib/${stage})
    endif()
  endforeach()

  if(VALVEMAP_FUZZ)
    add_subdirectory(fuzz)
  endif()
  add_subdirectory(apps)
  if(VALVEMAP_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
  if(VALVEMAP_BUILD_BENCHMARKS)
    add_subdirectory(bench)
  endif()
endif()

# find_package(valvemap) for controller projects: valvemap::runtime.
install(EXPORT valvemapTargets NAMESPACE valvemap:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/valvemap)
configure_package_config_file(cmake/valvemapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/valvemapConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/valvemap)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/valvemapConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/valvemapConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/valvemapConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/valvemap)
