# Scenarios live in scenario_<name>.cpp files and are listed in scenarios.cpp.
file(GLOB scenario_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenario_*.cpp)
bfsi_add_library(sim
  SOURCES case_schema.cpp scenario.cpp scenarios.cpp responses.cpp fluid_participant.cpp coupled_models.cpp run_checkpoint.cpp field_series.cpp geometry_series.cpp flow_run.cpp flow_statistics.cpp ${scenario_sources}
  DEPS bfsi_io)
# The simulation layer sits above every model library that exists.
foreach(lower mesh structure body fluid coupling)
  if(TARGET bfsi_${lower})
    target_link_libraries(bfsi_sim PUBLIC bfsi_${lower})
  endif()
endforeach()
