# scenario/: scenario files (YAML) → validated data in SI units, the collision world they describe,
# and the planning problem. Depends on solve/ and planning/ (a scenario holds a PlanningProblem);
# knows nothing of rendering or of the files a run writes.
find_package(yaml-cpp REQUIRED)

add_library(defvol_scenario STATIC
  planner_fields.cpp
  scenario_loader.cpp
  scenario_world.cpp
  yaml_fields.cpp
)
defvol_export_library(defvol_scenario scenario)
# yaml-cpp is PUBLIC: yaml_fields.h, the field readers, is part of the module's face.
target_link_libraries(defvol_scenario PUBLIC defvol_solve defvol_planning yaml-cpp
                                      PRIVATE $<BUILD_INTERFACE:defvol_options>)
