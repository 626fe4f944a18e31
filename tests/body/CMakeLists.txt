bfsi_add_test(test_body SOURCES test_rigid_body.cpp test_body_schema.cpp DEPS bfsi_body LABELS unit)
bfsi_add_test(test_body_verification SOURCES test_flying_body.cpp DEPS bfsi_body LABELS verification)
