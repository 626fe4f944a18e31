bfsi_add_test(test_coupling SOURCES test_acceleration.cpp test_scheme.cpp test_mapping.cpp DEPS bfsi_coupling LABELS unit)
bfsi_add_test(test_coupling_verification SOURCES test_added_mass.cpp test_flying_body_coupling.cpp
              DEPS bfsi_coupling LABELS verification)
