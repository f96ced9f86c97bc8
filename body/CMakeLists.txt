# body/: the deformable object — the lattice of point masses, its material, its energy as a sum of
# terms (the elastic models: springs, paper springs, finite elements), the constraints that hold it
# and the initial guess of its shape. Depends on Eigen alone; knows no solver, no obstacle, no
# planner.
add_library(defvol_body
  centre_line.cpp
  elastic_model.cpp
  energy.cpp
  fem_energy.cpp
  fem_model.cpp
  fem_mesh.cpp
  fixed_masses.cpp
  hyperelastic_law.cpp
  initial_guess.cpp
  lattice.cpp
  material.cpp
  pipe_constraint.cpp
  spring_model.cpp
)
defvol_export_library(defvol_body body)
target_link_libraries(defvol_body PUBLIC defvol_core Eigen3::Eigen
                                  PRIVATE $<BUILD_INTERFACE:defvol_options>)
target_compile_options(defvol_body PRIVATE $<$<CONFIG:Release>:-O3>)
