# sim/: the deformable lattice, its energy, constraints, initial guess, minimizers and shape checks.
# Depends on Eigen (and Spectra for eigenvalues) only; knows nothing of OMPL or OpenGL.
add_library(defvol_sim
  energy.cpp
  equilibrium_check.cpp
  fixed_masses.cpp
  initial_guess.cpp
  lattice.cpp
  line_search.cpp
  material.cpp
  minimize.cpp
  minimize_cg.cpp
  minimize_newton.cpp
  pipe_constraint.cpp
  reduced_hessian.cpp
  shape_checks.cpp
  skyline_ldlt.cpp
  stability.cpp
)
target_include_directories(defvol_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(defvol_sim PUBLIC Eigen3::Eigen PRIVATE Spectra::Spectra defvol_options)
target_compile_options(defvol_sim PRIVATE $<$<CONFIG:Release>:-O3>)
