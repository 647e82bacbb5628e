# Zone of confidence (thesis Sec. 3.3, the zone acceptance): %RSRE maps, the zone polygon and rectangle,
# per-run rectangles, the dynamic check with the line delay removed.
valvemap_add_library(NAME zone
  SOURCES zone_options.cc bin_axis.cc zone_shape.cc zone_map.cc zone_run.cc zone_analysis.cc
          zone_document.cc
  DEPS valvemap::base valvemap::log valvemap::signal valvemap::orifice valvemap::plot
       opencv_core opencv_imgproc)

valvemap_add_test(NAME zone_test
  SOURCES test/bin_axis_test.cc test/zone_shape_test.cc test/zone_map_test.cc
          test/zone_analysis_test.cc
  DEPS valvemap::zone)

# The zone acceptance on the virtual rig: its recordings, the real fitter, the truth columns.
valvemap_add_test(NAME zone_simulated_test
  SOURCES test/simulated_zone_test.cc
  DEPS valvemap::zone valvemap::sim)
