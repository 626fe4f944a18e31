# The coupling joins the flying body (body/) and the fluid models (fluid/), both below it.
bfsi_add_library(coupling
  SOURCES acceleration.cpp predictor.cpp coupling_scheme.cpp coupling_schema.cpp mapping.cpp added_mass.cpp
          flying_body_participant.cpp
  DEPS bfsi_body bfsi_fluid bfsi_io)
