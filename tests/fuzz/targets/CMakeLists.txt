# libFuzzer targets, one per parser (see tests/fuzz/FuzzInputs.h and scripts/test.sh's fuzz stage). Built only with
# -DBGONAV_BUILD_FUZZERS=ON and clang; the top-level CMakeLists.txt then instruments every library for coverage and
# with AddressSanitizer and UndefinedBehaviorSanitizer. The map parsers need only the world library.
foreach(target scenario rosMap movingAiMap warframeMap octoMap simSections movingAiProblems warframeProblems)
  add_executable(bgonav_fuzz_${target} fuzz_${target}.cpp)
  if(target STREQUAL "simSections")
    target_link_libraries(bgonav_fuzz_${target} PRIVATE bgonav::harness)
  else()
    target_link_libraries(bgonav_fuzz_${target} PRIVATE bgonav::world)
  endif()
  target_link_options(bgonav_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
