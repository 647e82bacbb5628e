# The valve datasheet (ISO 10770-1 static figures) from quasi-static valve tests: command
# staircase steps, the figures, the table and document, the one-page figure. Takes the
# thesis's primary-stage range from stage/thesis_parameters.h (header only).
valvemap_add_library(NAME datasheet
  SOURCES command_plateaus.cc valve_datasheet.cc datasheet_report.cc datasheet_figure.cc
  DEPS valvemap::base valvemap::log valvemap::plot nlohmann_json::nlohmann_json)
