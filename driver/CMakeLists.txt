find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(pdem_damper
  src/scene.cpp
  src/collision.cpp
)
add_library(pdem::damper ALIAS pdem_damper)
target_include_directories(pdem_damper PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdem_damper PUBLIC pdem::kernel PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(pdem_damper PRIVATE ${PDEM_WARNINGS})

add_executable(pdem src/main.cpp)
target_link_libraries(pdem PRIVATE pdem::damper CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(pdem PRIVATE ${PDEM_WARNINGS})
install(TARGETS pdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
