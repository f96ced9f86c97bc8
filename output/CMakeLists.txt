# output/: what a run writes — path.json (its writer and reader), report.json, the dense path's
# resampling, scenes, frames and figures drawn from a scenario, the glTF export, OMPL benchmark
# logs. A library so that tests and tools call it without the command line.
add_library(defvol_output STATIC
  dense_path.cpp
  figures.cpp
  gltf_export.cpp
  gltf_scene.cpp
  json_file.cpp
  minimize_json.cpp
  path_file.cpp
  report_file.cpp
  render_pipeline.cpp
  render_scene.cpp
)
defvol_export_library(defvol_output output)
target_link_libraries(defvol_output PUBLIC defvol_scenario defvol_planning defvol_render
                                           nlohmann_json::nlohmann_json
                                    PRIVATE fmt::fmt $<BUILD_INTERFACE:defvol_options>
                                            TinyGLTF::TinyGLTF)
