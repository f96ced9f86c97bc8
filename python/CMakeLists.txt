# python/: `import defvol`, a pybind11 module over the libraries the CLI uses, and its pytest
# suite (registered in ctest, label python). Built into ${CMAKE_BINARY_DIR}/python/defvol, beside
# a copy of the pure-Python layer, so PYTHONPATH=${CMAKE_BINARY_DIR}/python imports it.
# NO_EXTRAS: no link-time optimization of the whole libraries (minutes of linking on 2 cores).
pybind11_add_module(_defvol MODULE NO_EXTRAS
  src/conversions.cpp
  src/minimize_binding.cpp
  src/module.cpp
  src/plan_binding.cpp
  src/render_binding.cpp
  src/scenario_binding.cpp
)
target_link_libraries(_defvol PRIVATE defvol_output defvol_options)
set(DEFVOL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(_defvol PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DEFVOL_PYTHON_DIR}/defvol)
configure_file(defvol/__init__.py ${DEFVOL_PYTHON_DIR}/defvol/__init__.py COPYONLY)

# DEFVOL_INSTALL_PYTHONDIR: cmake/defvolInstallDirs.cmake.
install(TARGETS _defvol LIBRARY DESTINATION ${DEFVOL_INSTALL_PYTHONDIR}/defvol)
install(FILES defvol/__init__.py DESTINATION ${DEFVOL_INSTALL_PYTHONDIR}/defvol)

if(DEFVOL_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE _defvol_pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(_defvol_pytest_missing)
    message(STATUS "defvol: no pytest or numpy for ${Python_EXECUTABLE}: the Python tests are "
                   "not registered (apt-get install python3-pytest python3-numpy)")
  else()
    # No cache and no bytecode: nothing is written into the source tree. No faulthandler: the
    # scenario loader reads meshes in a forked child (core/child_process.h), and the corpus's
    # mesh that crashes assimp would have the child print pytest's crash report.
    add_test(NAME python_pytest
             COMMAND ${Python_EXECUTABLE} -B -m pytest -q -p no:cacheprovider -p no:faulthandler
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_pytest PROPERTIES
      LABELS python
      TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${DEFVOL_PYTHON_DIR};DEFVOL_BIN=$<TARGET_FILE:defvol>;DEFVOL_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()
