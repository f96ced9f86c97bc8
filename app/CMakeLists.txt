# app/: scenario files, and the CLI verbs as a thin layer over the libraries.
find_package(yaml-cpp REQUIRED)

# Scenario loading and the pipelines the verbs share, a library so that tests call them directly.
add_library(defvol_app STATIC
  json_file.cpp
  plan_output.cpp
  scenario_loader.cpp
  scenario_world.cpp
  yaml_fields.cpp
)
target_include_directories(defvol_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(defvol_app PUBLIC defvol_sim defvol_planning nlohmann_json::nlohmann_json
                                 PRIVATE yaml-cpp defvol_options)

add_executable(defvol
  bench_minimize.cpp
  bench_plan.cpp
  check_command.cpp
  main.cpp
  minimize_command.cpp
  pipe_options.cpp
  plan_command.cpp
)
target_link_libraries(defvol PRIVATE defvol_app defvol_options CLI11::CLI11 fmt::fmt)
