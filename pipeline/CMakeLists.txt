# One thin executable per stage: pipeline/tideplan-<stage>.cpp -> bin/tideplan-<stage>.
# Every program (stages, tests, benchmarks) links the allocation policy's object file itself:
# it replaces operator new, which only an object given to the linker is sure to do.
add_library(tideplan_allocation_policy OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/runtime/allocation_policy.cpp)

find_package(Threads REQUIRED)
add_library(tideplan_stage STATIC ${CMAKE_CURRENT_SOURCE_DIR}/stage/stage_main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stage/stage_guard.cpp)
target_include_directories(tideplan_stage PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tideplan_stage PUBLIC tideplan_io tideplan_planners CLI11::CLI11 Threads::Threads)

file(GLOB STAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tideplan-*.cpp)
foreach(src ${STAGE_SOURCES})
  get_filename_component(stage ${src} NAME_WE)
  add_executable(${stage} ${src} $<TARGET_OBJECTS:tideplan_allocation_policy>)
  target_link_libraries(${stage} PRIVATE tideplan_stage)
  set_target_properties(${stage} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
target_link_libraries(tideplan-synth-forecast PRIVATE tideplan_synthetic)
# The ensemble stage deals members over MPI ranks (Debian's OpenMPI); without mpirun it is one rank.
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(tideplan-ensemble PRIVATE MPI::MPI_CXX)
