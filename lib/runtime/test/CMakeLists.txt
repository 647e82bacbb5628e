# Runtime tests. The runtime is compiled four ways - as C and as C++, with vm_real double and
# float - and the same GoogleTest suite runs against each build. The C++ builds compile the very
# same .c files through runtime_as_cxx.cc with the strictest C++ warnings.
set(VALVEMAP_RUNTIME_TEST_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/valve_map_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/controller_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/map_update_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/steady_flow_test.cc)

foreach(variant IN ITEMS runtime_cxx runtime_cxx_float)
  add_library(valvemap_${variant} STATIC runtime_as_cxx.cc)
  target_include_directories(valvemap_${variant} PUBLIC ${PROJECT_SOURCE_DIR}/lib/runtime/include)
  target_compile_options(valvemap_${variant} PRIVATE -Wall -Wextra -Werror -pedantic)
endforeach()
target_compile_definitions(valvemap_runtime_cxx_float PUBLIC VM_REAL_FLOAT)

foreach(variant IN ITEMS runtime runtime_float runtime_cxx runtime_cxx_float)
  valvemap_add_test(NAME ${variant}_test
    SOURCES ${VALVEMAP_RUNTIME_TEST_SOURCES}
    DEPS valvemap_${variant} valvemap::orifice valvemap::kinematics)
endforeach()
# The suite passes double literals to float parameters on purpose (the rounding is the test).
target_compile_options(runtime_float_test PRIVATE -Wno-float-conversion)
target_compile_options(runtime_cxx_float_test PRIVATE -Wno-float-conversion)

# No heap: every public function runs under a linker wrap of the allocator that counts calls
# made from the runtime's objects; the program fails if there is one. A second check reads the
# archive's undefined symbols: libm's sqrt/exp/sin/cos (and float versions) are the only ones.
add_executable(runtime_no_malloc_test no_malloc_test.c)
set_target_properties(runtime_no_malloc_test PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(runtime_no_malloc_test PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(runtime_no_malloc_test PRIVATE valvemap_runtime
  -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=free)
add_test(NAME runtime_no_malloc_test COMMAND runtime_no_malloc_test)
set_tests_properties(runtime_no_malloc_test PROPERTIES LABELS unit TIMEOUT 900)

foreach(variant IN ITEMS runtime runtime_float)
  add_test(NAME ${variant}_symbols_test
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DARCHIVE=$<TARGET_FILE:valvemap_${variant}>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
  set_tests_properties(${variant}_symbols_test PROPERTIES LABELS unit TIMEOUT 900)
endforeach()
