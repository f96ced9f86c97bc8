# sim/: the deformable lattice, its energy, constraints, initial guess, minimizers and shape checks.
# Depends on Eigen, Spectra (eigenvalues), Bullet (collision world) and assimp (mesh files);
# knows nothing of OMPL or OpenGL.
add_library(defvol_sim
  cell_gjk.cpp
  collision_world.cpp
  configuration_check.cpp
  cylinder_collision_algorithm.cpp
  cylinder_distance.cpp
  energy.cpp
  fem_energy.cpp
  fem_mesh.cpp
  equilibrium_check.cpp
  fixed_masses.cpp
  hyperelastic_law.cpp
  initial_guess.cpp
  lattice.cpp
  line_search.cpp
  material.cpp
  mesh_frame.cpp
  mesh_import.cpp
  shape_solver.cpp
  minimize_cg.cpp
  minimize_newton.cpp
  pipe_constraint.cpp
  pipe_minimization.cpp
  reduced_hessian.cpp
  shape_checks.cpp
  shape_verdict.cpp
  skyline_ldlt.cpp
  stability.cpp
)
# Bullet's collision algorithm header stays out of the installed interface.
defvol_export_library(defvol_sim sim PRIVATE_HEADERS cylinder_collision_algorithm.h)
# Bullet in double precision, matching the lattice's positions (never mix with the float build).
# The DEFVOL_ prefix keeps its pkg-config variables apart from a consumer's own BULLET_*.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DEFVOL_BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(assimp REQUIRED)
# Spectra is header-only and used in sim/'s .cpp files alone: not part of the installed interface.
target_link_libraries(defvol_sim PUBLIC defvol_core Eigen3::Eigen
                                 PRIVATE $<BUILD_INTERFACE:Spectra::Spectra> PkgConfig::DEFVOL_BULLET
                                         assimp::assimp $<BUILD_INTERFACE:defvol_options>)
target_compile_options(defvol_sim PRIVATE $<$<CONFIG:Release>:-O3>)
