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
target_include_directories(defvol_sim PUBLIC ${PROJECT_SOURCE_DIR})
# Bullet in double precision, matching the lattice's positions (never mix with the float build).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(assimp REQUIRED)
target_link_libraries(defvol_sim PUBLIC defvol_core Eigen3::Eigen
                                 PRIVATE Spectra::Spectra PkgConfig::BULLET assimp::assimp defvol_options)
target_compile_options(defvol_sim PRIVATE $<$<CONFIG:Release>:-O3>)
