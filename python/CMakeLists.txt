# SPDX-License-Identifier: MIT
# `import pdem` (pdem/__init__.py over the extension pdem_module.cpp), built where pybind11 and NumPy are found
# for the Python of FindPython3 (scripts/setup.sh installs Debian's; the top
# CMakeLists.txt prefers /usr/bin/python3, whose packages they are).
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pdem: the Python module is not built (needs pybind11, NumPy and Python's headers: "
    "scripts/setup.sh installs them)")
  return()
endif()
# NO_EXTRAS: no link-time optimisation, whose serial link the CI machine would pay for nothing measured.
# The package, as installed: pdem/__init__.py beside the extension pdem/_pdem*.so (and, from pip, the
# scenes in pdem/scenes); the build tree's python/ holds the same package for PYTHONPATH.
pybind11_add_module(pdem_python MODULE NO_EXTRAS pdem_module.cpp)
set_target_properties(pdem_python PROPERTIES OUTPUT_NAME _pdem LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pdem
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/module.map)
target_link_libraries(pdem_python PRIVATE pdem::damper)
target_link_options(pdem_python PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/module.map)
target_compile_definitions(pdem_python PRIVATE PDEM_VERSION="${PROJECT_VERSION}"
  PDEM_SOURCE_SCENES="${PROJECT_SOURCE_DIR}/scenes")
target_compile_options(pdem_python PRIVATE ${PDEM_WARNINGS})
configure_file(pdem/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/pdem/__init__.py COPYONLY)
set(PDEM_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the package pdem is installed, relative to the prefix")
install(TARGETS pdem_python LIBRARY DESTINATION ${PDEM_PYTHON_INSTALL_DIR}/pdem)
install(FILES pdem/__init__.py DESTINATION ${PDEM_PYTHON_INSTALL_DIR}/pdem)
# The folder to put on PYTHONPATH in the build tree: the package's parent.
set(PDEM_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(PDEM_PYTHON_BUILT ON PARENT_SCOPE)
