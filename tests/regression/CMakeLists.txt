# Regression tests of the shipped cases against stored references (scripts/update-regression.sh);
# label regression-quick: matched by -L regression and by the CI preset's quick.
bfsi_add_test(test_regression SOURCES test_regression.cpp DEPS nlohmann_json::nlohmann_json LABELS regression-quick)
target_compile_definitions(test_regression PRIVATE BFSI_EXECUTABLE="$<TARGET_FILE:bfsi>")
add_dependencies(test_regression bfsi)
