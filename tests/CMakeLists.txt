# One Catch2 executable per tests/test_*.cpp, each test case registered with CTest.
include(Catch)
add_library(tideplan_catch_main OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/catch_main.cpp)
target_link_libraries(tideplan_catch_main PUBLIC Catch2::Catch2)
add_library(tideplan_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/fixtures.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/exact_solutions.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/reference_least_time.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/reference_shooting.cpp)
target_link_libraries(tideplan_test_support PUBLIC tideplan_io tideplan_synthetic Catch2::Catch2)
target_compile_definitions(tideplan_test_support PUBLIC
  TIDEPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TIDEPLAN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
target_include_directories(tideplan_test_support PUBLIC ${CMAKE_SOURCE_DIR})

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} $<TARGET_OBJECTS:tideplan_catch_main> $<TARGET_OBJECTS:tideplan_allocation_policy>)
  target_link_libraries(${name} PRIVATE tideplan_test_support tideplan_planners Catch2::Catch2)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()

# The mutation smoke run calls the scenario fuzz target's entry point (a plain function here).
target_sources(test_fuzz_smoke PRIVATE ${CMAKE_SOURCE_DIR}/fuzz/fuzz_scenario.cpp)

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} $<TARGET_OBJECTS:tideplan_allocation_policy>)
  target_link_libraries(${name} PRIVATE tideplan_test_support tideplan_planners)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()

# The layering rule, at the level of includes (the link-level half is in the top CMakeLists.txt).
add_test(NAME "layering: io never includes planners, core only itself"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.sh)
