# libFuzzer targets (clang only, Debian's libclang-rt-14-dev): the model loader, the
# scenario loader and --set. scripts/fuzz.sh builds and runs them (CI: 30 s each on the
# committed corpus, tests/fuzz/corpus); see docs/testing.md "Fuzzing".
option(VIBWALK_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(VIBWALK_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  function(vibwalk_fuzz_target name)
    add_executable(${name} ${name}.cpp)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_compile_definitions(${name} PRIVATE VIBWALK_SOURCE_DIR="${VIBWALK_SOURCE_DIR}")
    target_link_libraries(${name} PRIVATE ${ARGN} vibwalk_warnings)
  endfunction()
  vibwalk_fuzz_target(fuzz_model_loader vibwalk_model)
  vibwalk_fuzz_target(fuzz_scenario_loader vibwalk_setup vibwalk_model)
  vibwalk_fuzz_target(fuzz_set vibwalk_runner vibwalk_model)
endif()
