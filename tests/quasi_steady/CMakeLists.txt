bfsi_add_test(test_quasi_steady SOURCES test_quasi_steady.cpp DEPS bfsi_fluid bfsi_sim LABELS unit)
