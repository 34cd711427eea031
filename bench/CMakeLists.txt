find_package(benchmark REQUIRED)

add_executable(bench_bed bench_bed.cpp)
target_link_libraries(bench_bed PRIVATE pdem::kernel benchmark::benchmark)
target_compile_options(bench_bed PRIVATE ${PDEM_WARNINGS})

add_executable(bench_damper bench_damper.cpp)
target_link_libraries(bench_damper PRIVATE pdem::damper benchmark::benchmark)
target_compile_options(bench_damper PRIVATE ${PDEM_WARNINGS})
