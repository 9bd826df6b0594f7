# libFuzzer targets (clang only): tests/fuzz/<name>_fuzz.cpp, seeds in corpus/<name>/.
# scripts/fuzz configures a build with -fsanitize=fuzzer-no-link,address,undefined and runs
# them; scripts/test runs each for 30 seconds.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLOURISH_BUILD_FUZZ needs clang (CXX=clang++)")
endif()
set(FLOURISH_FUZZ_LIBS
  path_data flourish_svg
  svg_reader flourish_svg
  guide flourish_svg
  scene flourish_scene)
add_custom_target(fuzzers)
while(FLOURISH_FUZZ_LIBS)
  list(POP_FRONT FLOURISH_FUZZ_LIBS name lib)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${lib})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name}_fuzz)
endwhile()
