#include "scenario/planner_fields.h"

#include <limits>

#include "planning/planner_algorithms.h"

namespace defvol::yaml {

void readPlanner(const Field& field, PlannerSettings& p) {
  const Fields f(field, {"algorithm",
                         "range",
                         "nodes_per_deformation",
                         "neighbours",
                         "rigid_neighbours",
                         "connect_within_components",
                         "max_deforming_edge",
                         "enhancement_nodes",
                         "extend_query_ends",
                         "seed",
                         "time_limit",
                         "resolution",
                         "bridge_fraction",
                         "corridor_fraction",
                         "end_shape_fraction",
                         "corridors",
                         "passages",
                         "face_b_corridor",
                         "narrow_laying",
                         "blend_probe",
                         "conservative_advancement"});
  if (f.has("algorithm")) {
    const Field a = f.get("algorithm");
    const std::optional<PlannerAlgorithm> algorithm = plannerAlgorithm(a.string());
    if (!algorithm)
      a.fail("unknown planner algorithm '" + a.string() + "'", "one of " + plannerAlgorithmNames());
    p.algorithm = *algorithm;
  }
  if (f.has("range"))
    p.range = f.get("range").number(0.0, 100.0, true);
  if (f.has("nodes_per_deformation"))
    p.nodes_per_deformation = static_cast<int>(f.get("nodes_per_deformation").integer(1, 100000));
  if (f.has("neighbours"))
    p.neighbours = static_cast<int>(f.get("neighbours").integer(1, 10000));
  if (f.has("rigid_neighbours"))
    p.rigid_neighbours = static_cast<int>(f.get("rigid_neighbours").integer(0, 10000));
  if (f.has("max_deforming_edge"))
    p.max_deforming_edge = f.get("max_deforming_edge").number(0.0, 1e3);
  if (f.has("connect_within_components"))
    p.connect_within_components = f.get("connect_within_components").boolean();
  if (f.has("enhancement_nodes"))
    p.enhancement_nodes = static_cast<int>(f.get("enhancement_nodes").integer(0, 10000000));
  if (f.has("extend_query_ends"))
    p.extend_query_ends = f.get("extend_query_ends").boolean();
  if (f.has("seed"))
    p.seed = f.get("seed").seed();
  if (f.has("time_limit"))
    p.time_limit = f.get("time_limit").number(0.0, 1e7, true);
  if (f.has("resolution"))
    p.resolution = f.get("resolution").number(kMinResolution, 1.0);
  if (f.has("bridge_fraction"))
    p.bridge_fraction = f.get("bridge_fraction").number(0.0, 1.0);
  if (f.has("corridor_fraction"))
    p.corridor_fraction = f.get("corridor_fraction").number(0.0, 1.0);
  if (f.has("end_shape_fraction")) {
    const Field e = f.get("end_shape_fraction");
    p.end_shape_fraction = e.number(0.0, 1.0);
    if (p.corridor_fraction + p.end_shape_fraction > 1.0 + 1e-12)
      e.fail("corridor_fraction + end_shape_fraction is " +
                 formatNumber(p.corridor_fraction + p.end_shape_fraction) + ", above 1",
             "fractions of the deformations that add up to at most 1");
  }
  if (f.has("face_b_corridor"))
    p.face_b_corridor = f.get("face_b_corridor").boolean();
  if (f.has("narrow_laying"))
    p.narrow_laying = f.get("narrow_laying").boolean();
  if (f.has("blend_probe"))
    p.blend_probe = f.get("blend_probe").boolean();
  if (f.has("conservative_advancement"))
    p.conservative_advancement = f.get("conservative_advancement").boolean();
  if (f.has("passages"))
    p.passages = static_cast<int>(f.get("passages").integer(0, 1000));
  if (f.has("corridors"))
    p.corridors = static_cast<int>(f.get("corridors").integer(0, 20));
}

}  // namespace defvol::yaml
