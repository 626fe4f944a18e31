bfsi_add_library(io
  SOURCES schema.cpp schema_load.cpp schema_reference.cpp case.cpp case_toml.cpp enum_registry.cpp files.cpp run_folder.cpp checkpoint.cpp utf8.cpp
  DEPS bfsi_core tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
