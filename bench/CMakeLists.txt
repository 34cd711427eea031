find_package(benchmark REQUIRED)

add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE pdem::kernel benchmark::benchmark)
target_include_directories(bench_step PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(bench_step PRIVATE ${PDEM_WARNINGS})

add_executable(bench_bed bench_bed.cpp)
target_link_libraries(bench_bed PRIVATE pdem::kernel benchmark::benchmark)
target_compile_options(bench_bed PRIVATE ${PDEM_WARNINGS})
