# SPDX-License-Identifier: MIT
find_package(benchmark REQUIRED)

add_executable(bench_bed bench_bed.cpp)
target_link_libraries(bench_bed PRIVATE pdem::kernel pdem::kernel_internals benchmark::benchmark)
target_compile_options(bench_bed PRIVATE ${PDEM_WARNINGS})

add_executable(bench_damper bench_damper.cpp)
target_link_libraries(bench_damper PRIVATE pdem::damper benchmark::benchmark)
target_compile_options(bench_damper PRIVATE ${PDEM_WARNINGS})

# The list-layout study: its force loops are compiled for AVX-512 in their own
# object, and the benchmark skips itself on processors without.
add_executable(bench_list_layouts bench_list_layouts.cpp list_layouts_avx512.cpp)
target_link_libraries(bench_list_layouts PRIVATE pdem::damper pdem::kernel_internals benchmark::benchmark)
target_compile_options(bench_list_layouts PRIVATE ${PDEM_WARNINGS})
set_source_files_properties(list_layouts_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mfma;${PDEM_INTRINSICS_WARNINGS}")

add_executable(bench_state_arrays bench_state_arrays.cpp)
target_link_libraries(bench_state_arrays PRIVATE pdem::kernel benchmark::benchmark)
target_compile_options(bench_state_arrays PRIVATE ${PDEM_WARNINGS})
