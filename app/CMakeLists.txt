# app/: the CLI verbs, a thin layer over the libraries.
add_executable(defvol
  bench_minimize.cpp
  json_file.cpp
  main.cpp
  minimize_command.cpp
  pipe_options.cpp
)
target_include_directories(defvol PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(defvol PRIVATE defvol_sim defvol_options CLI11::CLI11 fmt::fmt
                                     nlohmann_json::nlohmann_json)
