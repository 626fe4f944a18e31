bfsi_add_test(test_sim SOURCES test_responses.cpp DEPS bfsi_sim LABELS unit)
