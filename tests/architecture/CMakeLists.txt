# Fails if a folder of src/ includes a header of a folder above it in the layer order.
add_test(NAME architecture.layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src "-DLAYERS=${BFSI_LAYERS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(architecture.layers PROPERTIES LABELS unit)
# The checker must itself catch a violation: run it on a tree with one.
add_test(NAME architecture.detects_violation
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/violation "-DLAYERS=core;io"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(architecture.detects_violation PROPERTIES LABELS unit WILL_FAIL TRUE)
