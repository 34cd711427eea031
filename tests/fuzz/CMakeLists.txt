# SPDX-License-Identifier: MIT
# libFuzzer targets (configure with -DCMAKE_CXX_COMPILER=clang++ -DPDEM_FUZZ=ON;
# the top-level CMakeLists.txt then instruments every target with the
# sanitizers and libFuzzer's coverage). fuzz_scene_bounded runs fuzz_scene for
# PDEM_FUZZ_SECONDS from the committed corpus and fails on any finding.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PDEM_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(PDEM_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz_scene_bounded test fuzzes, in seconds")

add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE pdem::damper)
target_compile_options(fuzz_scene PRIVATE ${PDEM_WARNINGS})
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)

add_test(NAME fuzz_scene_bounded COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_scene>
  ${PDEM_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/fuzz_scene-artifacts)
math(EXPR pdem_fuzz_timeout "${PDEM_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz_scene_bounded PROPERTIES LABELS fuzz TIMEOUT ${pdem_fuzz_timeout})
