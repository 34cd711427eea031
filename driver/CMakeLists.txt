find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED)

add_library(pdem_damper
  src/scene.cpp
  src/collision.cpp
  src/damper.cpp
  src/measurement.cpp
  src/output.cpp
  src/sweep.cpp
  src/trace.cpp
  src/commands.cpp
)
add_library(pdem::damper ALIAS pdem_damper)
target_include_directories(pdem_damper PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdem_damper PUBLIC pdem::kernel nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)
target_compile_options(pdem_damper PRIVATE ${PDEM_WARNINGS})
target_compile_definitions(pdem_damper PRIVATE PDEM_PLOT_SCRIPTS="${PROJECT_SOURCE_DIR}/perf")

add_executable(pdem src/main.cpp)
target_link_libraries(pdem PRIVATE pdem::damper CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(pdem PRIVATE ${PDEM_WARNINGS})
install(TARGETS pdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
