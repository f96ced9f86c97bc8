find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: fast, run under the sanitizers too (ctest -L unit).
add_executable(defvol_unit_tests
  test_bad_input.cpp
  test_collision_world.cpp
  test_cylinder_distance.cpp
  test_energy.cpp
  test_fem.cpp
  test_fuzz_regressions.cpp
  test_layering.cpp
  test_mesh_frames.cpp
  test_parse_number.cpp
  test_scenario.cpp
  test_shape_checks.cpp
  test_solvers.cpp
)
target_link_libraries(defvol_unit_tests PRIVATE defvol_output defvol_sim defvol_options
                                                GTest::gtest_main)
target_compile_definitions(defvol_unit_tests PRIVATE
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(defvol_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The planner end to end on the small scenario (a few seconds per plan).
add_executable(defvol_planning_tests test_planner.cpp test_corridor.cpp test_path_hash.cpp
                                      test_dense_path.cpp
                                      test_ordered_speculation.cpp)
target_link_libraries(defvol_planning_tests PRIVATE defvol_output defvol_planning defvol_options
                                                    GTest::gtest_main)
target_compile_definitions(defvol_planning_tests PRIVATE
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
gtest_discover_tests(defvol_planning_tests PROPERTIES LABELS planning DISCOVERY_TIMEOUT 60)

# The binary end to end (exit codes, JSON, errors).
add_executable(defvol_cli_tests test_cli.cpp)
target_link_libraries(defvol_cli_tests PRIVATE defvol_options defvol_render GTest::gtest_main
                                               nlohmann_json::nlohmann_json)
target_compile_definitions(defvol_cli_tests PRIVATE
  DEFVOL_BINARY="$<TARGET_FILE:defvol>"
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(defvol_cli_tests defvol)
gtest_discover_tests(defvol_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

if(DEFVOL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(defvol_microbench micro_benchmarks.cpp)
  target_link_libraries(defvol_microbench PRIVATE defvol_sim defvol_options benchmark::benchmark)
endif()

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
