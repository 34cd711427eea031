# SPDX-License-Identifier: MIT
add_library(pdem_kernel
  src/system.cpp
  src/neighbor_list.cpp
  src/scalar_kernels.cpp
  src/validation.cpp
  src/particles.cpp
  src/state_arrays.cpp
  src/threads.cpp
  src/dispatch.cpp
  src/simd_kernels_avx2.cpp
  src/simd_kernels_avx512.cpp
)
add_library(pdem::kernel ALIAS pdem_kernel)
set_target_properties(pdem_kernel PROPERTIES OUTPUT_NAME pdem_kernel EXPORT_NAME kernel)
# pdem/version.hpp, generated from the project's version.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/pdem/version.hpp @ONLY)
target_include_directories(pdem_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The kernel's internal headers (src/internal/pdem: the particle arrays, the
# neighbour list, the walls as the passes see them), not installed; the
# tests and benchmarks of this tree that use them link pdem::kernel_internals.
target_include_directories(pdem_kernel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/internal)
add_library(pdem_kernel_internals INTERFACE)
add_library(pdem::kernel_internals ALIAS pdem_kernel_internals)
target_include_directories(pdem_kernel_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/internal
  ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pdem_kernel_internals INTERFACE pdem_kernel)
target_compile_features(pdem_kernel PUBLIC cxx_std_20)
find_package(OpenMP REQUIRED)
# Private: a consumer links the OpenMP runtime but is not compiled with -fopenmp.
target_link_libraries(pdem_kernel PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(pdem_kernel PRIVATE ${PDEM_WARNINGS})
# One translation unit per instruction set; dispatch.cpp picks at run time.
set_source_files_properties(src/simd_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;${PDEM_INTRINSICS_WARNINGS}")
set_source_files_properties(src/simd_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mfma;${PDEM_INTRINSICS_WARNINGS}")
if(PDEM_NATIVE)
  target_compile_options(pdem_kernel PRIVATE -march=native)
endif()

# The C interface (include/pdem/pdem.h): a shared library, libpdem.so, whose only
# visible symbols are the pdem_* functions (the kernel inside it is hidden).
add_library(pdem_c SHARED src/c_api.cpp)
add_library(pdem::c ALIAS pdem_c)
set_target_properties(pdem_c PROPERTIES OUTPUT_NAME pdem EXPORT_NAME c VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(pdem_c PRIVATE PDEM_BUILDING_LIBRARY PDEM_VERSION="${PROJECT_VERSION}")
target_include_directories(pdem_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pdem_c PRIVATE pdem_kernel)
target_link_options(pdem_c PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/pdem.map)
# Every symbol resolved at link time, but for the sanitizers' runtime, which
# the executable that loads the library brings.
if(NOT PDEM_SANITIZE AND NOT PDEM_FUZZ)
  target_link_options(pdem_c PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(pdem_c PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/pdem.map)
target_compile_options(pdem_c PRIVATE ${PDEM_WARNINGS})

install(TARGETS pdem_kernel pdem_c EXPORT pdemTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/pdem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/pdem/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pdem)
