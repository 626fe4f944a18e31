bfsi_add_test(test_coupling SOURCES test_acceleration.cpp test_scheme.cpp test_mapping.cpp DEPS bfsi_coupling LABELS unit)
bfsi_add_test(test_coupling_verification SOURCES test_added_mass.cpp test_flying_body_coupling.cpp
              DEPS bfsi_coupling LABELS verification)
if(TARGET bfsi)
  bfsi_add_test(test_coupling_cases SOURCES test_coupling_cases.cpp DEPS nlohmann_json::nlohmann_json LABELS verification)
  target_compile_definitions(test_coupling_cases PRIVATE BFSI_EXECUTABLE="$<TARGET_FILE:bfsi>")
  add_dependencies(test_coupling_cases bfsi)
endif()
