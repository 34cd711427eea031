# SPDX-License-Identifier: MIT
# pdem's LAMMPS plugin, built by scripts/lammps-plugin against the headers
# of the LAMMPS it builds (LAMMPS_HEADER_DIR) and pdem's contact law
# (PDEM_SOURCE_DIR/kernel/include, header only). The plugin resolves LAMMPS's
# symbols from the lmp that loads it.
cmake_minimum_required(VERSION 3.20)
project(pdem_lammps_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(LAMMPS_HEADER_DIR "" CACHE PATH "The src folder of the LAMMPS source the lmp was built from")
set(PDEM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/.." CACHE PATH "pdem's source tree")
if(NOT EXISTS "${LAMMPS_HEADER_DIR}/lammpsplugin.h")
  message(FATAL_ERROR "LAMMPS_HEADER_DIR must be the src folder of a LAMMPS source tree (no lammpsplugin.h in "
    "'${LAMMPS_HEADER_DIR}')")
endif()
set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED)
add_library(pdemplugin MODULE pdem_plugin.cpp pair_pdem.cpp fix_wall_pdem.cpp compute_pdem_dissipation.cpp)
target_include_directories(pdemplugin PRIVATE ${LAMMPS_HEADER_DIR} ${PDEM_SOURCE_DIR}/kernel/include)
# LAMMPS's integer sizes as its CMake build sets them by default.
target_compile_definitions(pdemplugin PRIVATE LAMMPS_SMALLBIG)
target_link_libraries(pdemplugin PRIVATE MPI::MPI_CXX)
target_compile_options(pdemplugin PRIVATE -Wall -Wextra)
set_target_properties(pdemplugin PROPERTIES PREFIX "" LINK_FLAGS "-rdynamic")
