# ctest install.tree: `cmake --install BUILD --prefix PREFIX` into an empty prefix, then the layout
# docs/architecture.md "Installed targets" promises: the binary, the libraries, the headers under
# include/defvol/, the package config, the scenarios and assets; no test binaries, no private
# headers, no generated .inc data.
#   cmake -DBUILD=dir -DPREFIX=dir -DLIBDIR=lib -P install_tree.cmake
foreach(var BUILD PREFIX LIBDIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_tree.cmake: pass -D${var}=...")
  endif()
endforeach()

file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX}
                OUTPUT_QUIET RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD} failed (${rc}): ${err}\n"
                      "It needs the whole build: cmake --build ${BUILD} first.")
endif()

set(expected
  bin/defvol
  ${LIBDIR}/cmake/defvol/defvolConfig.cmake
  ${LIBDIR}/cmake/defvol/defvolConfigVersion.cmake
  ${LIBDIR}/cmake/defvol/defvolTargets.cmake
  ${LIBDIR}/cmake/defvol/defvolThirdPartyTargets.cmake
  include/defvol/core/result.h
  include/defvol/body/lattice.h
  include/defvol/geometry/collision_world.h
  include/defvol/solve/shape_solver.h
  include/defvol/planning/planner.h
  include/defvol/render/scene_renderer.h
  include/defvol/scenario/scenario_loader.h
  include/defvol/output/path_file.h
  share/defvol/scenarios/cable_frame.yaml
  share/defvol/scenarios/suite/flat_slot.yaml
  share/defvol/assets/window_frame.stl)
foreach(module IN ITEMS core geometry body solve planning render scenario output experiments)
  list(APPEND expected ${LIBDIR}/libdefvol_${module}.a)
endforeach()
# The Python module, when the build has one: installed, and importable from there alone.
if(PYTHONDIR)
  list(APPEND expected ${PYTHONDIR}/defvol/__init__.py)
endif()
foreach(path IN LISTS expected)
  if(NOT EXISTS ${PREFIX}/${path})
    message(FATAL_ERROR "the install lacks ${path} (under ${PREFIX})")
  endif()
endforeach()

set(unwanted
  include/defvol/geometry/cylinder_collision_algorithm.h  # includes Bullet's headers
  include/defvol/render/gl_functions.h               # includes OpenGL's
  include/defvol/app
  include/defvol/tests
  share/defvol/assets/make_assets.py)
foreach(path IN LISTS unwanted)
  if(EXISTS ${PREFIX}/${path})
    message(FATAL_ERROR "the install holds ${path}, which is not part of the package")
  endif()
endforeach()
file(GLOB binaries RELATIVE ${PREFIX}/bin ${PREFIX}/bin/*)
if(NOT binaries STREQUAL "defvol")
  message(FATAL_ERROR "bin/ should hold defvol alone, holds: ${binaries}")
endif()
file(GLOB_RECURSE generated RELATIVE ${PREFIX} ${PREFIX}/*.inc ${PREFIX}/*.cpp ${PREFIX}/*.dae)
if(generated)
  message(FATAL_ERROR "the install holds sources or unshippable meshes: ${generated}")
endif()
if(PYTHONDIR)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${PYTHONDIR} ${PYTHON} -c
            "import defvol; defvol.load_scenario('${PREFIX}/share/defvol/scenarios/small_post.yaml'); print(defvol.__file__)"
    RESULT_VARIABLE rc OUTPUT_VARIABLE where ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0 OR NOT where MATCHES "^${PREFIX}/")
    message(FATAL_ERROR "the installed Python module does not import from ${PREFIX}/${PYTHONDIR} "
                        "(${rc}, ${where}): ${err}")
  endif()
endif()
message(STATUS "installed into ${PREFIX}")
