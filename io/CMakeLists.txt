# Reading and writing the world's formats: model layouts (readers/), tideplan's artefacts
# (artefacts/), GIS products (exports/), the scenario (scenario/), projections and polygons
# (geo/), what the ingest and regrid stages do (stages/), and the pieces they share.
# io never sees planners/: products reach it as described layers (docs/architecture.md).
file(GLOB_RECURSE IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tideplan_io STATIC ${IO_SOURCES})
target_include_directories(tideplan_io PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(tideplan_io PUBLIC tideplan_core netCDF::netcdf GDAL::GDAL yaml-cpp OpenSSL::Crypto)
target_compile_definitions(tideplan_io PRIVATE
  TIDEPLAN_CONFIG_DIR="${CMAKE_SOURCE_DIR}/configs")
