# Log ingestion: rig CSV recordings in, SI columns with roles and metadata out (and back).
valvemap_add_library(NAME log
  SOURCES text.cc units.cc column_role.cc recording.cc csv_reader.cc csv_writer.cc
          recording_summary.cc
  DEPS valvemap::base)

valvemap_add_test(NAME log_test
  SOURCES test/units_test.cc test/column_role_test.cc test/csv_writer_test.cc test/csv_reader_test.cc
          test/csv_reader_badinput_test.cc test/recording_summary_test.cc
  DEPS valvemap::log)
