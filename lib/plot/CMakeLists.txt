# Figures (PNG) for every stage: charts and heat maps drawn with OpenCV (core, imgproc), written
# with libspng.
valvemap_add_library(NAME plot
  SOURCES axis.cc color.cc frame.cc chart.cc heat_map.cc png_file.cc
  DEPS valvemap::base opencv_core opencv_imgproc PkgConfig::SPNG)

valvemap_add_test(NAME plot_test
  SOURCES test/axis_test.cc test/color_test.cc test/chart_test.cc test/heat_map_test.cc
  DEPS valvemap::plot PkgConfig::SPNG)
