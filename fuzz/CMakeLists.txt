# libFuzzer harnesses (BFSI_BUILD_FUZZERS, clang): one executable per reader of hostile input, each
# linking only the libraries it needs. scripts/fuzz.sh builds and runs them on the corpus of corpus/.
function(bfsi_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE bfsi_options ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endfunction()

add_custom_target(fuzzers)
bfsi_add_fuzzer(fuzz_case DEPS bfsi_sim)
bfsi_add_fuzzer(fuzz_msh DEPS bfsi_mesh)
bfsi_add_fuzzer(fuzz_csv DEPS bfsi_doe)
bfsi_add_fuzzer(fuzz_factors DEPS bfsi_doe)
bfsi_add_fuzzer(fuzz_surrogate DEPS bfsi_doe)
