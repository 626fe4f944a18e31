configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/version.hpp @ONLY)
# Every subcommand lives in its own cmd_<name>.cpp and registers itself from main.cpp.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
bfsi_add_library(cli
  SOURCES schemas.cpp file_kind.cpp batch.cpp study.cpp campaign.cpp campaign_sensitivity.cpp ${command_sources}
  DEPS CLI11::CLI11)
# The CLI sits on top: it links every library that exists.
foreach(layer IN LISTS BFSI_LAYERS)
  if(TARGET bfsi_${layer} AND NOT layer STREQUAL "cli")
    target_link_libraries(bfsi_cli PUBLIC bfsi_${layer})
  endif()
endforeach()
add_executable(bfsi main.cpp)
target_link_libraries(bfsi PRIVATE bfsi_cli)
add_dependencies(bfsi bfsi_gmsh_module)  # the module is found beside the executable
