bfsi_add_library(body
  SOURCES rigid_body.cpp flying_body.cpp body_schema.cpp
  DEPS bfsi_io)
# The strip models (structure/) sit below the body; strip_model.hpp is header-only until they land.
if(TARGET bfsi_structure)
  target_link_libraries(bfsi_body PUBLIC bfsi_structure)
endif()
