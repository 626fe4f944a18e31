list(APPEND BFSI_FLUID_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/coefficient_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/quasi_steady.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../fluid_schema.cpp)
