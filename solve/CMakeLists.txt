# solve/: the body's minimum-energy shape and whether it may rest there — ShapeSolver (Newton with
# a banded factorization, nonlinear CG, line search), the reduced Hessian, stability, the shape
# checks and the one configuration verdict. Depends on body/ and geometry/ (self-intersection and
# placement among obstacles), Eigen and Spectra (eigenvalues).
add_library(defvol_solve
  configuration_check.cpp
  equilibrium_check.cpp
  line_search.cpp
  minimize_cg.cpp
  minimize_newton.cpp
  pipe_minimization.cpp
  reduced_hessian.cpp
  shape_checks.cpp
  shape_solver.cpp
  verdict.cpp
  skyline_ldlt.cpp
  stability.cpp
)
defvol_export_library(defvol_solve solve)
# Spectra is header-only and used in solve/'s .cpp files alone: not part of the installed interface.
target_link_libraries(defvol_solve PUBLIC defvol_body defvol_geometry
                                   PRIVATE $<BUILD_INTERFACE:Spectra::Spectra>
                                           $<BUILD_INTERFACE:defvol_options>)
target_compile_options(defvol_solve PRIVATE $<$<CONFIG:Release>:-O3>)
