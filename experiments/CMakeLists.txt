# experiments/: running the planner and the physics to measure them, and the files of that work —
# bench runs and their OMPL benchmark logs (the format, written and read), sweeps (the manifest
# and its task numbering, the folder tasks share, the merge and its table), the CalculiX
# reference. Above output/ (it writes path files and reports through it); app/ and python/ use it.
add_library(defvol_experiments STATIC
  benchmark_log.cpp
  calculix_reference.cpp
  ompl_log.cpp
  sweep_folder.cpp
  sweep_manifest.cpp
  sweep_merge.cpp
)
defvol_export_library(defvol_experiments experiments)
target_link_libraries(defvol_experiments PUBLIC defvol_output defvol_scenario
                                         PRIVATE fmt::fmt $<BUILD_INTERFACE:defvol_options>)
