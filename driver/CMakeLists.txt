# SPDX-License-Identifier: MIT
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(pdem_damper
  src/scene.cpp
  src/scene_files.cpp
  src/collision.cpp
  src/damper.cpp
  src/measurement.cpp
  src/stationarity.cpp
  src/check.cpp
  src/output.cpp
  src/output_folder.cpp
  src/state_file.cpp
  src/sweep.cpp
  src/merge.cpp
  src/trace.cpp
  src/zero_restitution.cpp
  src/model_device.cpp
  src/model_output.cpp
  src/resonance.cpp
  src/resonance_run.cpp
  src/resonance_sweep.cpp
  src/commands.cpp
  src/wall_clock.cpp
  src/csv_header.cpp
  src/scene_bench.cpp
  src/parallel_for.cpp
)
add_library(pdem::damper ALIAS pdem_damper)
set_target_properties(pdem_damper PROPERTIES EXPORT_NAME damper)
# Installed, its headers sit in include/pdem/damper and are included by their own names ("damper.hpp").
target_include_directories(pdem_damper PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pdem/damper>)
target_link_libraries(pdem_damper PUBLIC pdem::kernel nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX Eigen3::Eigen)
target_compile_options(pdem_damper PRIVATE ${PDEM_WARNINGS})
# The commit every output names (meta.commit), read at every build (not
# once at configure: a pdem rebuilt from changed sources must say so);
# "-dirty" where the tree has uncommitted changes.
set(PDEM_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/pdem_commit.hpp)
add_custom_target(pdem_commit_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUTPUT=${PDEM_COMMIT_HEADER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${PDEM_COMMIT_HEADER})
add_dependencies(pdem_damper pdem_commit_header)
target_include_directories(pdem_damper PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(pdem_damper PRIVATE PDEM_PLOT_SCRIPTS="${PROJECT_SOURCE_DIR}/perf"
  PDEM_SOURCE_SCENES="${PROJECT_SOURCE_DIR}/scenes"
  PDEM_VERSION="${PROJECT_VERSION}")

add_executable(pdem src/main.cpp)
add_dependencies(pdem pdem_commit_header)
target_include_directories(pdem PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(pdem PRIVATE PDEM_VERSION="${PROJECT_VERSION}")
target_link_libraries(pdem PRIVATE pdem::damper CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(pdem PRIVATE ${PDEM_WARNINGS})
install(TARGETS pdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# pdem(1), from the executable's own --help texts (help2man; scripts/setup.sh installs it), installed
# under share/man/man1.
find_program(PDEM_HELP2MAN help2man)
if(PDEM_HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pdem.1
    COMMAND ${PROJECT_SOURCE_DIR}/cmake/man_page.sh $<TARGET_FILE:pdem> ${PROJECT_VERSION} ${CMAKE_CURRENT_BINARY_DIR}/pdem.1
    DEPENDS pdem ${PROJECT_SOURCE_DIR}/cmake/man_page.sh VERBATIM)
  add_custom_target(pdem_man_page ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/pdem.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pdem.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "pdem: no man page (help2man not found: scripts/setup.sh installs it)")
endif()
# The damper library for other programs (find_package(pdem COMPONENTS damper)),
# its own export set so that a kernel-only consumer needs none of its dependencies.
install(TARGETS pdem_damper EXPORT pdemDamperTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT pdemDamperTargets NAMESPACE pdem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pdem)
file(GLOB PDEM_DAMPER_HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)
install(FILES ${PDEM_DAMPER_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pdem/damper)
# What `pdem --plot` runs and the scenes the guide names, beside the executable.
install(FILES ${PROJECT_SOURCE_DIR}/perf/plot_sweep.py ${PROJECT_SOURCE_DIR}/perf/plot_trace.py
  ${PROJECT_SOURCE_DIR}/perf/plot_output.py ${PROJECT_SOURCE_DIR}/perf/pdem_csv.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pdem/plot)
file(GLOB PDEM_SCENES ${PROJECT_SOURCE_DIR}/scenes/*.toml)
install(FILES ${PDEM_SCENES} DESTINATION ${CMAKE_INSTALL_DATADIR}/pdem/scenes)
