# valvemap runtime: C99 control library for the controller (no heap, no stdio, libm only).
# Configures with no third-party package. Two builds of the same sources: valvemap::runtime
# (vm_real = double) and valvemap::runtime_float (vm_real = float, VM_REAL_FLOAT), both
# installed and exported in valvemapTargets for find_package(valvemap).
set(VALVEMAP_RUNTIME_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/arm_kinematics.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/feedforward_controller.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/first_order_inverse.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/map_update.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/metering.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/spool_controller.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/steady_flow.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/valve_map.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/zone.c)
# Strict C99: the build itself is the first test (-Werror).
set(VALVEMAP_RUNTIME_C_FLAGS -std=c99 -Wall -Wextra -Werror -pedantic)

find_library(VALVEMAP_LIBM m)

foreach(variant IN ITEMS runtime runtime_float)
  add_library(valvemap_${variant} STATIC ${VALVEMAP_RUNTIME_SOURCES})
  add_library(valvemap::${variant} ALIAS valvemap_${variant})
  set_target_properties(valvemap_${variant} PROPERTIES
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF EXPORT_NAME ${variant})
  target_compile_options(valvemap_${variant} PRIVATE ${VALVEMAP_RUNTIME_C_FLAGS})
  target_include_directories(valvemap_${variant} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/valvemap>)
  if(VALVEMAP_LIBM)
    target_link_libraries(valvemap_${variant} PUBLIC m)
  endif()
  install(TARGETS valvemap_${variant} EXPORT valvemapTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endforeach()
target_compile_definitions(valvemap_runtime_float PUBLIC VM_REAL_FLOAT)
install(DIRECTORY include/runtime DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/valvemap)

if(VALVEMAP_BUILD_TESTS AND NOT VALVEMAP_RUNTIME_ONLY)
  add_subdirectory(test)
endif()
