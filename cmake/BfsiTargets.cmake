# Helpers that give every bfsi target the same flags, include root and test labels.

set(BFSI_LAYERS core io mesh structure body fluid coupling sim doe report cli)

add_library(bfsi_options INTERFACE)
target_compile_features(bfsi_options INTERFACE cxx_std_20)
target_compile_options(bfsi_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                              -Wold-style-cast -Wcast-align -Woverloaded-virtual)
# GCC 12 reports false -Wrestrict / -Wstringop-overflow on std::string concatenation at -O2/-O3
# (GCC bug 105651): they would break -Werror builds on correct code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(bfsi_options INTERFACE -Wno-restrict -Wno-stringop-overflow)
endif()
if(BFSI_WERROR)
  target_compile_options(bfsi_options INTERFACE -Werror)
endif()
if(BFSI_SANITIZE)
  target_compile_options(bfsi_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(bfsi_options INTERFACE -fsanitize=address,undefined)
endif()
# Fuzzing: every library gets libFuzzer's coverage instrumentation and the sanitizers; only the
# harnesses of fuzz/ link libFuzzer itself (-fsanitize=fuzzer, fuzz/CMakeLists.txt).
if(BFSI_BUILD_FUZZERS)
  target_compile_options(bfsi_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(bfsi_options INTERFACE -fsanitize=address,undefined)
endif()

# bfsi_add_library(NAME SOURCES ... DEPS ...): the library of one folder of src/, target bfsi_NAME.
function(bfsi_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(bfsi_${name} STATIC ${ARG_SOURCES})
  target_include_directories(bfsi_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(bfsi_${name} PUBLIC bfsi_options ${ARG_DEPS})
endfunction()

# bfsi_add_test(NAME SOURCES ... DEPS ... LABELS ...): one GoogleTest executable, its tests labelled.
function(bfsi_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE bfsi_options ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE BFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BFSI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # A test that meshes opens the Gmsh module at run time: build it with the test.
  if(TARGET bfsi_gmsh_module)
    add_dependencies(${name} bfsi_gmsh_module)
  endif()
  # One label per executable: gtest_discover_tests cannot pass a list (use "validation-quick" for a
  # short validation test that CI runs, matched by both -L validation and -L quick).
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()
