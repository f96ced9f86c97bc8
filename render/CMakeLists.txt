# render/: headless OpenGL (OSMesa) rendering of scenes, PNG files, image comparison, figures.
# Depends on sim/ types only (the lattice, triangle meshes); knows nothing of OMPL or scenarios.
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
target_include_directories(defvol_render PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa alone: with libGL linked as well, GL calls go to the wrong dispatch and stop working.
find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
target_include_directories(defvol_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(defvol_render PUBLIC defvol_core defvol_sim Eigen3::Eigen Threads::Threads
                                    PRIVATE ${OSMESA_LIBRARY} PNG::PNG defvol_options)
target_compile_options(defvol_render PRIVATE $<$<CONFIG:Release>:-O3>)
