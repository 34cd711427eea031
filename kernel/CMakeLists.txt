add_library(pdem_kernel
  src/system.cpp
  src/neighbor_list.cpp
  src/scalar_kernels.cpp
  src/validation.cpp
  src/particles.cpp
  src/state_arrays.cpp
  src/dispatch.cpp
  src/simd_kernels_avx2.cpp
  src/simd_kernels_avx512.cpp
)
add_library(pdem::kernel ALIAS pdem_kernel)
set_target_properties(pdem_kernel PROPERTIES OUTPUT_NAME pdem_kernel EXPORT_NAME kernel)
target_include_directories(pdem_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pdem_kernel PUBLIC cxx_std_20)
find_package(OpenMP REQUIRED)
target_link_libraries(pdem_kernel PUBLIC OpenMP::OpenMP_CXX)
target_compile_options(pdem_kernel PRIVATE ${PDEM_WARNINGS})
# One translation unit per instruction set; dispatch.cpp picks at run time.
set_source_files_properties(src/simd_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;${PDEM_INTRINSICS_WARNINGS}")
set_source_files_properties(src/simd_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mfma;${PDEM_INTRINSICS_WARNINGS}")
if(PDEM_NATIVE)
  target_compile_options(pdem_kernel PRIVATE -march=native)
endif()

install(TARGETS pdem_kernel EXPORT pdemTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/pdem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
