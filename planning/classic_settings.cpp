#include "planning/classic_settings.h"

namespace defvol {

PlannerSettings classicSettings(PlannerSettings s) {
  s.algorithm = PlannerAlgorithm::kPRM;
  s.rigid_neighbours = 0;
  s.connect_within_components = true;
  s.end_shape_fraction = 0.0;
  s.corridors = 1;
  s.face_b_corridor = false;
  s.passages = 0;
  s.narrow_laying = false;
  s.extend_query_ends = false;
  s.blend_probe = false;
  s.conservative_advancement = false;
  s.threads = 1;
  return s;
}

}  // namespace defvol
