# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(pdem VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(PDEM_NATIVE "Build for this machine's instruction set only (-march=native), for benchmarking" OFF)
option(PDEM_BUILD_DRIVER "Build the damper driver and the pdem executable" ON)
option(PDEM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PDEM_BUILD_PYTHON "Build the Python module (import pdem) where pybind11 and NumPy are found" ON)
# Debian's Python, for which scripts/setup.sh installs NumPy, pybind11 and
# matplotlib, rather than another python3 first on the PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and the tests run")
endif()
# scripts/test's sanitizer and fuzz stages (clang): every target, the
# per-instruction-set kernels included, gets the sanitizers; PDEM_FUZZ adds
# libFuzzer's coverage instrumentation and the targets in tests/fuzz.
option(PDEM_SANITIZE "Build every target with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PDEM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies PDEM_SANITIZE)" OFF)
if(PDEM_SANITIZE OR PDEM_FUZZ)
  set(PDEM_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_compile_options(${PDEM_SANITIZER_FLAGS})
  add_link_options(${PDEM_SANITIZER_FLAGS})
endif()
if(PDEM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
include(CTest)
include(GNUInstallDirs)

# Warnings are part of the code's quality bar; they are kept at zero.
set(PDEM_WARNINGS -Wall -Wextra -Wpedantic)
# For code compiled for an instruction set: GCC 12 warns falsely
# ((maybe-)uninitialized) inside its own AVX-512 intrinsic headers.
set(PDEM_INTRINSICS_WARNINGS "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(PDEM_INTRINSICS_WARNINGS "-Wno-maybe-uninitialized;-Wno-uninitialized")
endif()

add_subdirectory(kernel)
if(PDEM_BUILD_DRIVER)
  add_subdirectory(driver)
endif()
if(PDEM_BUILD_PYTHON AND PDEM_BUILD_DRIVER)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(PDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Install and export pdem::kernel for find_package(pdem).
include(CMakePackageConfigHelpers)
install(EXPORT pdemTargets NAMESPACE pdem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pdem)
configure_package_config_file(cmake/pdemConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/pdemConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pdem)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pdemConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pdemConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pdemConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pdem)
# pkg-config for the C interface, relocatable: its prefix is the path from
# its own folder up to the install prefix.
file(RELATIVE_PATH PDEM_PC_TO_PREFIX "/root/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/root")
string(REGEX REPLACE "/$" "" PDEM_PC_TO_PREFIX "${PDEM_PC_TO_PREFIX}")
configure_file(cmake/pdem.pc.in ${CMAKE_CURRENT_BINARY_DIR}/pdem.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pdem.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# The Fortran module's source: a module file is specific to the compiler
# that writes it, so the consumer compiles this with its own.
install(FILES fortran/pdem.f90 DESTINATION ${CMAKE_INSTALL_DATADIR}/pdem/fortran)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
