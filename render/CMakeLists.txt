# render/: headless OpenGL (OSMesa) rendering of scenes, PNG files, image comparison, figures.
# Depends on geometry/ types only (points, triangle meshes): it draws a plain grid of points with
# values per point, not the body; knows nothing of OMPL, solvers or scenarios.
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)  # the PNG encoders (ordered_png_writer.h)
add_library(defvol_render
  camera.cpp
  colour_map.cpp
  figure.cpp
  gl_functions.cpp
  image.cpp
  image_compare.cpp
  lattice_surface.cpp
  ordered_png_writer.cpp
  osmesa_context.cpp
  png_io.cpp
  scene.cpp
  scene_renderer.cpp
  text.cpp
)
# The GL loader's header (OpenGL's core-profile declarations) stays out of the installed interface.
defvol_export_library(defvol_render render PRIVATE_HEADERS gl_functions.h)
include(defvolThirdPartyTargets)  # defvol::osmesa
if(NOT TARGET defvol::osmesa)
  message(FATAL_ERROR "render/ needs ${DEFVOL_THIRD_PARTY_MISSING}")
endif()
target_link_libraries(defvol_render PUBLIC defvol_core defvol_geometry Eigen3::Eigen
                                           Threads::Threads
                                    PRIVATE defvol::osmesa PNG::PNG $<BUILD_INTERFACE:defvol_options>)
target_compile_options(defvol_render PRIVATE $<$<CONFIG:Release>:-O3>)
