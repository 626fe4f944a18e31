bfsi_add_test(test_sim SOURCES test_responses.cpp test_flow_statistics.cpp test_geometry_series.cpp test_run_checkpoint.cpp DEPS bfsi_sim LABELS unit)
bfsi_add_test(test_capsule_trends SOURCES test_capsule_trends.cpp DEPS bfsi_sim LABELS validation-quick)
