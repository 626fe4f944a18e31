# The flying body carries the strip models of structure/, the folder below it.
bfsi_add_library(body
  SOURCES rigid_body.cpp flying_body.cpp body_schema.cpp
  DEPS bfsi_structure bfsi_io)
