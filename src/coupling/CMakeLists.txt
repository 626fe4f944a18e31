bfsi_add_library(coupling
  SOURCES acceleration.cpp predictor.cpp coupling_scheme.cpp coupling_schema.cpp mapping.cpp added_mass.cpp
          flying_body_participant.cpp
  DEPS bfsi_body bfsi_io)
# The fluid models sit below the coupling; link them once they exist.
if(TARGET bfsi_fluid)
  target_link_libraries(bfsi_coupling PUBLIC bfsi_fluid)
endif()
