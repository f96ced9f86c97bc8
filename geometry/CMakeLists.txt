# geometry/: obstacles and distances — a Bullet collision world over the body's convex cells,
# exact cylinder distances, GJK between small point sets, a tree per mesh for distances to it,
# triangle meshes from files and their frames. Takes
# plain points and cells, not the body. Depends on Eigen, Bullet and assimp.
add_library(defvol_geometry
  gjk.cpp
  triangle_bvh.cpp
  collision_world.cpp
  cylinder_collision_algorithm.cpp
  cylinder_distance.cpp
  mesh_frame.cpp
  mesh_import.cpp
)
# Bullet's collision algorithm header stays out of the installed interface.
defvol_export_library(defvol_geometry geometry PRIVATE_HEADERS cylinder_collision_algorithm.h)
# Bullet in double precision, matching the body's positions (never mix with the float build).
# The DEFVOL_ prefix keeps its pkg-config variables apart from a consumer's own BULLET_*.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DEFVOL_BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(assimp REQUIRED)
target_link_libraries(defvol_geometry PUBLIC defvol_core Eigen3::Eigen
                                      PRIVATE PkgConfig::DEFVOL_BULLET assimp::assimp
                                              $<BUILD_INTERFACE:defvol_options>)
target_compile_options(defvol_geometry PRIVATE $<$<CONFIG:Release>:-O3>)
