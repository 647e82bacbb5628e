# Log ingestion: rig recordings in (CSV, MAT, HDF5), SI columns with roles and metadata out (and
# CSV back). matio and HDF5 are private to this stage: nothing past it sees a file format.
valvemap_add_library(NAME log
  SOURCES text.cc units.cc column_role.cc recording.cc csv_reader.cc csv_writer.cc
          recording_summary.cc recording_format.cc signal_table.cc matlab_layout.cc matlab_reader.cc
          hdf5_reader.cc isolated_reader.cc recording_reader.cc
  DEPS valvemap::base)
target_link_libraries(valvemap_log PRIVATE PkgConfig::MATIO hdf5::hdf5 ZLIB::ZLIB)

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
