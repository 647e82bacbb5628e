# Batch regression (the closed-loop and regression acceptance): a TOML manifest of cases over recorded data, run as child
# processes of the tools in parallel, checked against expected figures with tolerances.
valvemap_add_library(NAME regress
  SOURCES glob_expansion.cc manifest.cc manifest_template.cc regress_record.cc shard_merge.cc fleet_summary.cc check.cc zone_overlap.cc shard.cc child_process.cc case_run.cc regression.cc
          regress_report.cc manifest_update.cc
  DEPS valvemap::base valvemap::zone nlohmann_json::nlohmann_json)
# toml++ compiled into its one includer (manifest.cc, header-only mode) instead of linked as
# libtomlplusplus.so: one shared library fewer for every tool to map at start-up.
target_include_directories(valvemap_regress PRIVATE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(valvemap_regress PRIVATE TOML_HEADER_ONLY=1)


valvemap_add_test(NAME regress_test
  SOURCES test/manifest_test.cc test/manifest_badinput_test.cc test/check_test.cc test/shard_test.cc
          test/manifest_update_test.cc test/regress_report_test.cc test/child_process_test.cc
          test/manifest_template_test.cc test/manifest_values_test.cc test/shard_merge_test.cc test/fleet_summary_test.cc
  DEPS valvemap::regress LibXml2::LibXml2)
