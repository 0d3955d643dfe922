# The mathematics: grids, flow fields, value-function solvers. No file I/O here. Also the
# memory policy of every program (allocation_policy.cpp replaces operator new; the static
# archive supplies it before libstdc++, as tests/test_allocation_policy.cpp checks).
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tideplan_core STATIC ${CORE_SOURCES})
target_include_directories(tideplan_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tideplan_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
