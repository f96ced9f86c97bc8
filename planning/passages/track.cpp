#include "planning/passages/track.h"

#include "planning/corridor/opening_axis.h"
#include "planning/corridor/pipe_laying.h"

namespace defvol {

std::vector<double> trackArcs(const Track& track, double to, int steps) {
  std::vector<double> arcs;
  for (int k = 1; k <= steps; ++k)
    arcs.push_back(track.a + (to - track.a) * k / steps);
  return arcs;
}

std::vector<Configuration> followTrack(const Track& track, const Eigen::Isometry3d& pose,
                                       const std::vector<double>& arcs, double h) {
  std::vector<Configuration> out;
  Eigen::Vector3d y = pose.linear().col(1);
  for (const double sa : arcs) {
    const double sb = sa + track.length;
    const PipeEnds ends{track.curve.at(sa), track.curve.at(sb), track.curve.tangent(sa, h),
                        track.curve.tangent(sb, h)};
    const Configuration unrolled = configurationOf(ends, 0.0);
    const Eigen::Vector3d x = unrolled.pose.linear().col(0);
    Configuration cfg = configurationOf(ends, rollOnto(x, unrolled.pose.linear().col(1), y));
    y = cfg.pose.linear().col(1);
    out.push_back(cfg);
  }
  return out;
}

}  // namespace defvol
