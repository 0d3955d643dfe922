# One Catch2 executable per tests/test_*.cpp, each test case registered with CTest.
include(Catch)
add_library(tideplan_catch_main OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/catch_main.cpp)
target_link_libraries(tideplan_catch_main PUBLIC Catch2::Catch2)
add_library(tideplan_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/fixtures.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/exact_solutions.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/reference_least_time.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/reference_depth_time.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/reference_shooting.cpp)
target_link_libraries(tideplan_test_support PUBLIC tideplan_io tideplan_synthetic Catch2::Catch2)
target_compile_definitions(tideplan_test_support PUBLIC
  TIDEPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TIDEPLAN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
target_include_directories(tideplan_test_support PUBLIC ${CMAKE_SOURCE_DIR})

# The in-process tests that `make test` also runs under AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/sanitizer-smoke, label "sanitize"): the readers, the
# scenario loader, regrid, the solvers and the planners, without the stage programs and
# clients, so that the sanitized build stays small (docs/fuzzing.md).
set(SANITIZE_SUBSET test_scenario_validation test_fuzz_regressions test_ingest_cf test_ingest_roms
  test_ingest_delft3d test_regrid_delft3d test_regrid_polygons test_regrid_value_function
  test_shore_points test_steady_solver test_still_water_departures test_hold_last_and_single_time
  test_planners_trajectory test_planners_departure_choice test_mission_solver test_map_layers test_clock
  test_target_approach test_grid_masks test_lookahead_path test_path_polish)
# The longest tests first, so that `ctest -j` does not leave one running alone at the end.
set(LONG_TESTS test_value_reference_sado test_mission_sado test_ensemble_mpi test_export_qgis_project
  test_export_unattended test_synthetic_forecast test_hostile_makefile)

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} $<TARGET_OBJECTS:tideplan_catch_main> $<TARGET_OBJECTS:tideplan_allocation_policy>)
  target_link_libraries(${name} PRIVATE tideplan_test_support tideplan_planners Catch2::Catch2)
  set(properties)
  if(name IN_LIST SANITIZE_SUBSET)
    list(APPEND properties LABELS sanitize)
  endif()
  if(name IN_LIST LONG_TESTS)
    list(APPEND properties COST 1000)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: " WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PROPERTIES ${properties})
endforeach()
add_custom_target(sanitize_subset DEPENDS ${SANITIZE_SUBSET})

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
