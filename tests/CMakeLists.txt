# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

function(pdem_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pdem::damper pdem::kernel_internals GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${PDEM_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

pdem_test(test_hertz_collision)
pdem_test(test_restitution)
pdem_test(test_oblique_impact)
pdem_test(test_conservation)
pdem_test(test_elastic_gas)
pdem_test(test_ledger)
pdem_test(test_neighbor_list)
pdem_test(test_boundaries)
pdem_test(test_input_validation)
pdem_test(test_damper)
pdem_test(test_specialized_kernels)
pdem_test(test_vector_kernels)
pdem_test(test_threads)
pdem_test(test_memory)
pdem_test(test_allocation)
pdem_test(test_allocation_failure)
pdem_test(test_sweep_cases)
pdem_test(test_zero_restitution)
pdem_test(test_resonance)
pdem_test(test_portable_random)
pdem_test(test_check)
pdem_test(test_stationarity)
pdem_test(test_state_file)
pdem_test(test_state_arrays)
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(test_state_arrays PRIVATE Eigen3::Eigen)  # pdem/eigen.hpp
# The C interface, through the shared library as a C host links it.
pdem_test(test_c_api)
target_link_libraries(test_c_api PRIVATE pdem::c)

# parse_scene, the fuzz target's entry, against load_scene on the scenes and the fuzz corpus.
add_executable(test_parse_scene fuzz/test_parse_scene.cpp)
target_link_libraries(test_parse_scene PRIVATE pdem::damper GTest::gtest_main)
target_compile_options(test_parse_scene PRIVATE ${PDEM_WARNINGS})
target_compile_definitions(test_parse_scene PRIVATE PDEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  PDEM_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
gtest_discover_tests(test_parse_scene DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_test(NAME cli_exit_codes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:pdem>)
add_test(NAME cli_scene_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_scene_errors.sh $<TARGET_FILE:pdem>)
add_test(NAME pdem_check_passes_unchanged_and_fails_perturbed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_pdem_check.sh
  $<TARGET_FILE:pdem> ${PROJECT_SOURCE_DIR}/scenes)
add_test(NAME cli_hostile_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_hostile_input.sh $<TARGET_FILE:pdem>
  ${PROJECT_SOURCE_DIR}/scenes)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
# State files and --dump trajectories read by ASE, and pdem run --continue.
add_test(NAME trajectories_read_by_ase COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_trajectories.py
  $<TARGET_FILE:pdem> ${PROJECT_SOURCE_DIR}/scenes)
add_test(NAME sweep_csv_json_agree COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_outputs.py
  $<TARGET_FILE:pdem> ${PROJECT_SOURCE_DIR}/scenes/paper-empty.toml)
add_test(NAME sweep_shards_merge_to_the_whole_sweep COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_shards.py $<TARGET_FILE:pdem> ${PROJECT_SOURCE_DIR}/scenes/paper-empty.toml)
add_test(NAME pdem_bench_writes_google_benchmark_json COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/check_pdem_bench.py $<TARGET_FILE:pdem> ${PROJECT_SOURCE_DIR}/scenes/paper-optimum.toml)
add_test(NAME consumer_links_installed_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CXX_COMPILER})
add_test(NAME vector_code_defines_no_shared_symbols
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_isa_symbols.sh $<TARGET_FILE:pdem_kernel>)
add_test(NAME paper_report_verdicts_follow_their_rules COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/check_write_report.py ${PROJECT_SOURCE_DIR})
add_test(NAME resonance_search_on_the_analytic_oscillator COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/check_resonance_cli.py $<TARGET_FILE:pdem> ${PROJECT_SOURCE_DIR}/scenes/paper-empty.toml)

# The longest tests start first under ctest -j (a fresh build folder has no
# timings yet): sanitized, they take minutes.
set_tests_properties(resonance_search_on_the_analytic_oscillator sweep_shards_merge_to_the_whole_sweep
  PROPERTIES COST 1000)

# With PDEM_FUZZ=ON (clang): the libFuzzer targets and their bounded run (label fuzz).
if(PDEM_FUZZ)
  add_subdirectory(fuzz)
endif()

# `import pdem` (python), where it is built.
if(PDEM_PYTHON_BUILT)
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_python.py
    ${PROJECT_SOURCE_DIR}/scenes)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "PYTHONPATH=${PDEM_PYTHON_MODULE_DIR}")
  # pip install . into a virtual environment, for the Python the module is built for.
  add_test(NAME python_pip_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_pip_install.sh ${PROJECT_SOURCE_DIR}
    ${PROJECT_BINARY_DIR})
endif()
