# planning/: the quasi-static PRM on OMPL — state space, sampler, validity checker, continuation
# local planner, deterministic roadmap driver, dense paths and smoothing; workspace corridors in
# corridor/. Depends on solve/ (and so body/, geometry/) and OMPL; knows nothing of OpenGL.
find_package(ompl REQUIRED)  # OMPL 1.5.2 on Debian: variables, not targets; its ompl.pc is broken
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(Threads REQUIRED)  # parallel edge checks (planning_workers.h)

add_library(defvol_planning
  classic_settings.cpp
  configuration.cpp
  configuration_space.cpp
  configuration_validity_checker.cpp
  continuation_motion_validator.cpp
  deformation_sampler.cpp
  local_planner.cpp
  motion_records.cpp
  ordered_speculation.cpp
  path_smoothing.cpp
  path_recheck.cpp
  path_check.cpp
  path_measures.cpp
  path_replay.cpp
  planner.cpp
  planner_algorithms.cpp
  planning_context.cpp
  planning_stats.cpp
  planning_workers.cpp
  quasi_static_prm.cpp
  samplers/bridge_test.cpp
  samplers/corridor_laying.cpp
  samplers/end_shapes.cpp
  samplers/sampling_draws.cpp
  search.cpp
  passages/arc_track.cpp
  passages/end_track.cpp
  passages/free_space_probe.cpp
  passages/opening_track.cpp
  passages/passage_sampler.cpp
  passages/taut_way.cpp
  passages/threading_route.cpp
  passages/threading_sampler.cpp
  passages/track.cpp
  passages/track_fit.cpp
  corridor/corridor.cpp
  corridor/corridor_guide.cpp
  corridor/grid_search.cpp
  corridor/opening_axis.cpp
  corridor/pipe_laying.cpp
)
include(defvolThirdPartyTargets)  # defvol::ompl
defvol_export_library(defvol_planning planning)
target_link_libraries(defvol_planning PUBLIC defvol_solve defvol::ompl Boost::serialization
                                             Boost::filesystem Boost::system Threads::Threads
                                      PRIVATE $<BUILD_INTERFACE:defvol_options>)
target_compile_options(defvol_planning PRIVATE $<$<CONFIG:Release>:-O3>)
