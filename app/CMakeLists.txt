# app/: the command-line verbs, a thin layer over the libraries: parse options, call them, print,
# write files.
add_executable(defvol
  bench_fidelity.cpp
  bench_minimize.cpp
  bench_plan.cpp
  bench_render.cpp
  bench_suite.cpp
  batch_scripts.cpp
  check_command.cpp
  compare_command.cpp
  figures_command.cpp
  interrupt.cpp
  main.cpp
  minimize_command.cpp
  option_checks.cpp
  pipe_options.cpp
  plan_command.cpp
  plan_pipeline.cpp
  render_command.cpp
  render_options.cpp
  sweep_command.cpp
  sweep_run_command.cpp
  sweep_submit_command.cpp
  sweep_support.cpp
  sweep_task.cpp
)
target_link_libraries(defvol PRIVATE defvol_experiments defvol_output defvol_scenario defvol_options CLI11::CLI11
                                     fmt::fmt)
# Where `run`, `figures` and `bench render` find the shipped scenarios when not installed.
target_compile_definitions(defvol PRIVATE DEFVOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Installed beside share/defvol, where shippedScenarioDir() looks first.
install(TARGETS defvol RUNTIME DESTINATION ${DEFVOL_INSTALL_BINDIR})
