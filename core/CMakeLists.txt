# The mathematics: grids (grid/), flow fields and obstacles (flow/), value-function solvers
# (solver/). No file I/O here.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tideplan_core STATIC ${CORE_SOURCES})
target_include_directories(tideplan_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tideplan_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
