cmake_minimum_required(VERSION 3.25)
project(tideplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# make fuzz: a clang build of the libraries instrumented for libFuzzer, ASan and UBSan, and
# the fuzz targets of fuzz/ (scripts/fuzz runs them).
option(TIDEPLAN_FUZZ "build the libFuzzer targets (clang)" OFF)
if(TIDEPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(netCDF REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Catch2 2 REQUIRED)

# The version and commit go into every artefact's provenance.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE TIDEPLAN_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TIDEPLAN_GIT_COMMIT)
  set(TIDEPLAN_GIT_COMMIT unknown)
endif()
configure_file(io/version.hpp.in ${CMAKE_BINARY_DIR}/generated/tideplan/version.hpp @ONLY)

add_subdirectory(core)
add_subdirectory(planners)
add_subdirectory(io)
add_subdirectory(synthetic)
add_subdirectory(pipeline)

enable_testing()
add_subdirectory(tests)
if(TIDEPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()

# The layering rule at link level (docs/architecture.md): io writes products without the
# planners that make them, and core links no project library.
foreach(lower tideplan_core tideplan_io)
  get_target_property(linked ${lower} LINK_LIBRARIES)
  foreach(upper tideplan_planners tideplan_synthetic tideplan_stage)
    if(upper IN_LIST linked)
      message(FATAL_ERROR "${lower} links ${upper}: io and core must not depend on planners, synthetic or the stages")
    endif()
  endforeach()
endforeach()
