# valvemap runtime: C99 control library for the controller (no heap, no stdio, libm only).
# Configures with no third-party package. Being built out (issue 7).
add_library(valvemap_runtime INTERFACE)
add_library(valvemap::runtime ALIAS valvemap_runtime)
target_include_directories(valvemap_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS valvemap_runtime EXPORT valvemapTargets)
