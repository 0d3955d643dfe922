# Reading and writing the world's formats: scenario YAML, NetCDF artefacts, model layouts, GIS files.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tideplan_io STATIC ${IO_SOURCES})
target_include_directories(tideplan_io PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(tideplan_io PUBLIC tideplan_core tideplan_planners netCDF::netcdf GDAL::GDAL yaml-cpp OpenSSL::Crypto)
target_compile_definitions(tideplan_io PRIVATE
  TIDEPLAN_CONFIG_DIR="${CMAKE_SOURCE_DIR}/configs")
