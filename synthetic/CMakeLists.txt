# The synthetic Sado forecast: a harmonic tide on an idealised estuary and on the real Sado
# coastline, written in the Delft3D-FLOW layout. Used by tideplan-synth-forecast and the
# tests only; no stage of the chain links it.
file(GLOB SYNTHETIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tideplan_synthetic STATIC ${SYNTHETIC_SOURCES})
target_include_directories(tideplan_synthetic PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tideplan_synthetic PUBLIC tideplan_io)
