bfsi_add_library(sim
  SOURCES case_schema.cpp
  DEPS bfsi_io)
