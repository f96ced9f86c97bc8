find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: fast, run under the sanitizers too (ctest -L unit).
add_executable(defvol_unit_tests
  test_bad_input.cpp
  test_circular_theta.cpp
  test_collision_world.cpp
  test_cylinder_distance.cpp
  test_energy.cpp
  test_fem.cpp
  test_free_space_probe.cpp
  test_fuzz_regressions.cpp
  test_gltf_export.cpp
  test_interpolation.cpp
  test_layering.cpp
  test_mesh_frames.cpp
  test_ompl_log.cpp
  test_parse_number.cpp
  test_scenario.cpp
  test_shape_checks.cpp
  test_solvers.cpp
  test_sweep_manifest.cpp
  test_passages.cpp
  test_threading.cpp
  test_triangle_bvh.cpp
)
target_link_libraries(defvol_unit_tests PRIVATE defvol_experiments defvol_output defvol_solve defvol_options
                                                TinyGLTF::TinyGLTF GTest::gtest_main)
target_compile_definitions(defvol_unit_tests PRIVATE
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(defvol_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The planner end to end on the small scenario (a few seconds per plan).
add_executable(defvol_planning_tests test_planner.cpp test_corridor.cpp test_path_hash.cpp
  test_quasi_static_prm.cpp
                                      test_dense_path.cpp
                                      test_ordered_speculation.cpp)
target_link_libraries(defvol_planning_tests PRIVATE defvol_experiments defvol_output defvol_planning defvol_options
                                                    GTest::gtest_main)
target_compile_definitions(defvol_planning_tests PRIVATE
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(defvol_planning_tests PROPERTIES LABELS planning DISCOVERY_TIMEOUT 60)

# The binary end to end (exit codes, JSON, errors).
add_executable(defvol_cli_tests test_cli.cpp test_cli_refusals.cpp test_cli_sweep.cpp)
target_link_libraries(defvol_cli_tests PRIVATE defvol_options defvol_render defvol_experiments defvol_output
                                               GTest::gtest_main nlohmann_json::nlohmann_json)
# node runs the Khronos glTF validator (tools/gltf, installed by tools/install-deps.sh).
find_program(DEFVOL_NODE node)
if(NOT DEFVOL_NODE)
  message(WARNING "node not found: the glTF validator tests will fail (tools/install-deps.sh)")
  set(DEFVOL_NODE "")
endif()
target_compile_definitions(defvol_cli_tests PRIVATE
  DEFVOL_BINARY="$<TARGET_FILE:defvol>"
  TEST_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_cache"
  NODE_BINARY="${DEFVOL_NODE}"
  GLTF_VALIDATOR="${PROJECT_SOURCE_DIR}/tools/gltf/validate.mjs"
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(defvol_cli_tests defvol)
gtest_discover_tests(defvol_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

if(DEFVOL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(defvol_microbench micro_benchmarks.cpp)
  target_link_libraries(defvol_microbench PRIVATE defvol_solve defvol_options benchmark::benchmark)
endif()

# A sweep through a real Slurm: a private one-node cluster started and stopped by the script (as
# root, with Debian's slurm-wlm and munge; exit 77, a skip, without them). Not in the default run,
# which should not start daemons: `tools/test.sh --slurm` (and CI) runs it, alone.
add_test(NAME slurm.one_node_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/one_node_sweep.sh $<TARGET_FILE:defvol>
                 ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(slurm.one_node_sweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77
                     TIMEOUT 900 RUN_SERIAL TRUE)

# The renderer (OSMesa, headless): PNG files, comparison, projection, golden images.
add_executable(defvol_render_tests test_render.cpp test_render_pipeline.cpp
                                  test_ordered_png_writer.cpp)
find_package(ZLIB REQUIRED)  # to forge PNG headers (their CRC)
target_link_libraries(defvol_render_tests PRIVATE defvol_render defvol_output defvol_options
                                                  ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(defvol_render_tests PRIVATE
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(defvol_render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# The installed tree: `cmake --install` into a prefix in the build folder, the installed binary
# run from it, and a project outside the tree (tests/consumer/) built against it with
# find_package(defvol). The install needs every target built, so these come after a whole build
# (tools/test.sh); install.tree sets the prefix up for the other two (a ctest fixture).
set(install_prefix ${CMAKE_CURRENT_BINARY_DIR}/install_test)
add_test(NAME install.tree
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${install_prefix}
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                 -DPYTHONDIR=$<$<BOOL:${DEFVOL_PYTHON}>:${DEFVOL_INSTALL_PYTHONDIR}>
                 -DPYTHON=${Python_EXECUTABLE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_tree.cmake)
add_test(NAME install.binary
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${install_prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_binary.cmake)
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${install_prefix} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_consumer.cmake)
set_tests_properties(install.tree PROPERTIES LABELS install FIXTURES_SETUP defvol_installed)
set_tests_properties(install.binary install.consumer PROPERTIES LABELS install
                     FIXTURES_REQUIRED defvol_installed)
