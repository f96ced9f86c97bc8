# libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link) where the fuzz targets read
# input: core/ and scenario/ whole, and the files of body/, geometry/, render/, output/ and experiments/ that parse or check
# what a file says (meshes, materials, lattices, constraints; PNGs; path.json; OMPL logs and sweep manifests). The fuzzer is guided by
# the branches of that code; a fault anywhere else it reaches is still caught, since ASan and
# UBSan instrument everything.
#
# Not the physics and the planner: the instrumentation calls a hook at every comparison, and
# the same tree builds the sanitizer tests (tools/build_trees.sh), whose planning tests ran 3.2x
# longer with it (PlannerThreads.SameBytesForOneTwoAndFourThreads: 167 s against 52 s; 70 s
# with all of output/ instrumented, whose dense path the planning tests measure).
set(_defvol_fuzz_coverage -fsanitize=fuzzer-no-link)
foreach(target defvol_core defvol_scenario)
  target_compile_options(${target} PRIVATE ${_defvol_fuzz_coverage})
endforeach()
set(_body_readers lattice.cpp material.cpp pipe_constraint.cpp)
list(TRANSFORM _body_readers PREPEND ${PROJECT_SOURCE_DIR}/body/)
set_source_files_properties(${_body_readers} DIRECTORY ${PROJECT_SOURCE_DIR}/body
                            PROPERTIES COMPILE_OPTIONS ${_defvol_fuzz_coverage})
set(_geometry_readers mesh_frame.cpp mesh_import.cpp)
list(TRANSFORM _geometry_readers PREPEND ${PROJECT_SOURCE_DIR}/geometry/)
set_source_files_properties(${_geometry_readers} DIRECTORY ${PROJECT_SOURCE_DIR}/geometry
                            PROPERTIES COMPILE_OPTIONS ${_defvol_fuzz_coverage})
set_source_files_properties(${PROJECT_SOURCE_DIR}/render/png_io.cpp
                            DIRECTORY ${PROJECT_SOURCE_DIR}/render
                            PROPERTIES COMPILE_OPTIONS ${_defvol_fuzz_coverage})
set(_experiments_readers ompl_log.cpp sweep_manifest.cpp)
list(TRANSFORM _experiments_readers PREPEND ${PROJECT_SOURCE_DIR}/experiments/)
set_source_files_properties(${_experiments_readers} DIRECTORY ${PROJECT_SOURCE_DIR}/experiments
                            PROPERTIES COMPILE_OPTIONS ${_defvol_fuzz_coverage})
set(_output_readers json_file.cpp path_file.cpp)
list(TRANSFORM _output_readers PREPEND ${PROJECT_SOURCE_DIR}/output/)
set_source_files_properties(${_output_readers} DIRECTORY ${PROJECT_SOURCE_DIR}/output
                            PROPERTIES COMPILE_OPTIONS ${_defvol_fuzz_coverage})
