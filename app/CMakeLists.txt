# app/: scenario files, and the CLI verbs as a thin layer over the libraries.
find_package(yaml-cpp REQUIRED)

# Scenario loading and the pipelines the verbs share, a library so that tests call them directly.
add_library(defvol_app STATIC
  dense_path.cpp
  figures.cpp
  json_file.cpp
  plan_output.cpp
  render_pipeline.cpp
  render_scene.cpp
  scenario_loader.cpp
  scenario_world.cpp
  yaml_fields.cpp
)
target_include_directories(defvol_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(defvol_app PUBLIC defvol_sim defvol_planning defvol_render
                                        nlohmann_json::nlohmann_json
                                 PRIVATE yaml-cpp fmt::fmt defvol_options)

add_executable(defvol
  bench_minimize.cpp
  bench_plan.cpp
  bench_render.cpp
  bench_suite.cpp
  benchmark_log.cpp
  check_command.cpp
  compare_command.cpp
  figures_command.cpp
  main.cpp
  minimize_command.cpp
  pipe_options.cpp
  plan_command.cpp
  plan_pipeline.cpp
  render_command.cpp
  render_options.cpp
)
target_link_libraries(defvol PRIVATE defvol_app defvol_options CLI11::CLI11 fmt::fmt)
# Where `run`, `figures` and `bench render` find the shipped scenarios when not installed.
target_compile_definitions(defvol PRIVATE DEFVOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
