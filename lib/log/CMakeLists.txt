# Log ingestion: rig recordings in (CSV, MAT, HDF5), SI columns with roles and metadata out (and
# CSV back). Nothing past this stage sees a file format.
valvemap_add_library(NAME log
  SOURCES text.cc units.cc column_role.cc recording.cc csv_reader.cc csv_writer.cc
          recording_summary.cc recording_format.cc signal_table.cc isolated_reader.cc
          reader_program.cc recording_reader.cc
  DEPS valvemap::base)

# The MAT and HDF5 parsers, linked only by valvemap-read (apps/valvemap-read), the process
# valvemap::log reads those files through (isolated_reader.h): the tools load neither matio nor
# libhdf5.
valvemap_add_library(NAME log_formats
  SOURCES matlab_layout.cc matlab_reader.cc hdf5_reader.cc binary_signals.cc
  DEPS valvemap::log)
target_link_libraries(valvemap_log_formats PRIVATE PkgConfig::MATIO hdf5::hdf5 ZLIB::ZLIB)

valvemap_add_test(NAME log_test
  SOURCES test/units_test.cc test/column_role_test.cc test/csv_writer_test.cc test/csv_reader_test.cc
          test/csv_reader_badinput_test.cc test/recording_summary_test.cc
  DEPS valvemap::log)

# The MAT and HDF5 readers; the tests write their files with matio and the HDF5 C API
# (tests/support/recording_files.h).
valvemap_add_test(NAME log_formats_test
  SOURCES test/recording_reader_test.cc test/recording_reader_badinput_test.cc
          test/isolated_reader_test.cc
  DEPS valvemap::log PkgConfig::MATIO hdf5::hdf5 ZLIB::ZLIB)
if(TARGET log_formats_test)
  # The reading process isolated_reader_test starts in place of valvemap-read, to die, hang or
  # run out of memory on purpose.
  add_executable(isolated_child test/isolated_child.cc)
  target_link_libraries(isolated_child PRIVATE valvemap::log)
  target_compile_options(isolated_child PRIVATE ${VALVEMAP_CXX_WARNINGS})
  add_dependencies(log_formats_test isolated_child)
  target_compile_definitions(log_formats_test PRIVATE VALVEMAP_ISOLATED_CHILD="$<TARGET_FILE:isolated_child>")
endif()
