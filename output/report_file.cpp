#include "output/report_file.h"

#include <algorithm>

#include "body/elastic_model.h"
#include "planning/planner_algorithms.h"

namespace defvol {

namespace {

nlohmann::json settingsJson(const PlannerSettings& settings) {
  return {{"algorithm", toString(settings.algorithm)},
          {"range", settings.range},
          {"seed", settings.seed},
          {"time_limit", settings.time_limit},
          {"nodes_per_deformation", settings.nodes_per_deformation},
          {"neighbours", settings.neighbours},
          {"rigid_neighbours", settings.rigid_neighbours},
          {"connect_within_components", settings.connect_within_components},
          {"max_deforming_edge", settings.max_deforming_edge},
          {"enhancement_nodes", settings.enhancement_nodes},
          {"extend_query_ends", settings.extend_query_ends},
          {"resolution", settings.resolution},
          {"bridge_fraction", settings.bridge_fraction},
          {"corridor_fraction", settings.corridor_fraction},
          {"end_shape_fraction", settings.end_shape_fraction},
          {"corridors", settings.corridors},
          {"passages", settings.passages},
          {"face_b_corridor", settings.face_b_corridor},
          {"narrow_laying", settings.narrow_laying},
          {"blend_probe", settings.blend_probe},
          {"conservative_advancement", settings.conservative_advancement},
          {"solver", toString(settings.solver)},
          {"warm_start", settings.warm_start},
          {"cache", settings.cache},
          {"threads", settings.threads}};
}

nlohmann::json timeJson(const PlanReport& r) {
  const PlanningStats& st = r.stats;
  const PhaseTimes& p = r.phases;
  // The phases are wall time; minimization and collision are work summed over the threads.
  return {{"total", r.seconds},
          {"start_and_goal", p.start_and_goal},
          {"setup", p.setup},
          {"corridor", st.corridor.seconds},
          {"search", p.search},
          {"smoothing", p.smoothing},
          {"dense_path", p.dense_path},
          {"minimization", st.work.minimization_seconds},
          {"collision", st.work.collision_seconds},
          {"threads", st.parallel.threads},
          {"parallel", st.parallel.seconds},
          {"worker_busy", st.parallel.worker_busy_seconds}};
}

nlohmann::json roadmapJson(const PlanReport& r) {
  const PlanningStats& st = r.stats;
  return {{"nodes", r.nodes},
          {"edges", r.edges},
          {"components", r.components},
          {"deformations_sampled", st.sampling.deformations_sampled},
          {"deformations_valid", st.sampling.deformations_valid},
          {"deformations_laid", st.sampling.deformations_laid},
          {"deformations_laid_valid", st.sampling.deformations_laid_valid},
          {"placements_laid_free", st.sampling.placements_laid_free},
          {"corridor_length", st.corridor.length},
          {"corridor_outcome", st.corridor.outcome},
          {"corridor_cells", st.corridor.cells},
          {"corridor_cells_measured", st.corridor.measured},
          {"corridor_routes", st.corridor.routes},
          {"end_shapes_placed", st.sampling.end_shapes_placed},
          {"placements_tried", st.sampling.placements_tried},
          {"placements_free", st.sampling.placements_free},
          {"passages",
           {{"proposed", st.passages.proposed},
            {"tracks", st.passages.tracks},
            {"arcs_valid", st.passages.arcs_valid},
            {"states", st.passages.states},
            {"states_free", st.passages.states_free},
            {"fitted", st.passages.fitted},
            {"fitted_free", st.passages.fitted_free},
            {"between", st.passages.between},
            {"crept", st.passages.crept},
            {"threaded", st.passages.threaded},
            {"steered", st.passages.steered},
            {"steered_free", st.passages.steered_free},
            {"relaxed", st.passages.relaxed},
            {"held", st.passages.held},
            {"chains", st.passages.runs}}},
          {"minimizations", st.work.minimizations},
          {"collision_checks", st.work.collision_checks},
          {"local_steps", st.edges.local_steps}};
}

nlohmann::json edgesJson(const PlanningStats& st) {
  nlohmann::json rejected;
  for (int k = 1; k < kFaultCount; ++k)
    rejected[toString(static_cast<Fault>(k))] = st.edges.rejected[k];
  // With several threads, edges checked ahead and then not needed count as tried (and in the
  // minimization and collision times, which are summed over threads).
  return {{"tried", st.edges.tried},
          {"valid", st.edges.valid},
          {"cached", st.edges.cached},
          {"retried", st.edges.retried},
          {"discarded", st.parallel.edges_discarded},
          {"rejected", rejected}};
}

/// The solved path's measures.
nlohmann::json pathReportJson(const Scenario& sc, const PlanResult& result) {
  const PlanReport& r = result.report;
  nlohmann::json by_obstacle = nlohmann::json::array();
  for (size_t o = 0; o < r.clearance_by_obstacle.size() && o < sc.obstacles.size(); ++o) {
    const bool base = o < r.anchor_base.size() && r.anchor_base[o];
    by_obstacle.push_back({{"name", sc.obstacles[o].name},
                           {"min_clearance", r.clearance_by_obstacle[o]},
                           {"anchor_base", base}});
  }
  return {{"waypoints", r.waypoints},
          {"states", result.path.size()},
          {"length", r.length},
          {"max_energy", r.max_energy},
          {"min_clearance", r.min_clearance},
          {"min_clearance_between_states", r.min_clearance_between},
          {"clearance_by_obstacle", by_obstacle},
          {"max_step", r.max_step},
          {"step_bound", r.step_bound},
          {"before_smoothing",
           {{"waypoints", r.waypoints_before_smoothing},
            {"length", r.length_before_smoothing},
            {"max_energy", r.max_energy_before_smoothing}}}};
}

}  // namespace

nlohmann::json reportJson(const Scenario& sc, const PlannerSettings& settings,
                          const PlanResult& result) {
  const PlanReport& r = result.report;
  const PlanningStats& st = r.stats;
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["scenario_file"] = sc.path;
  j["status"] = toString(r.status);
  if (!r.message.empty())
    j["message"] = r.message;
  // The object as planned: a report read on its own says which energy its shapes minimize.
  j["object"] = {
      {"model", sc.problem.object.modelName()},
      {"lattice",
       {sc.problem.object.dims[0], sc.problem.object.dims[1], sc.problem.object.dims[2]}},
      {"spacing",
       {sc.problem.object.spacing[0], sc.problem.object.spacing[1], sc.problem.object.spacing[2]}},
      {"zeta", sc.problem.object.springs.zeta}};
  for (const auto& [key, value] : modelParameters(sc.problem.object))
    j["object"][key] = value;
  j["settings"] = settingsJson(settings);
  j["time"] = timeJson(r);
  j["roadmap"] = roadmapJson(r);
  j["edges"] = edgesJson(st);
  if (r.status == PlanStatus::kSolved)
    j["path"] = pathReportJson(sc, result);
  return j;
}

}  // namespace defvol
