// Passages (planning/passages/): the arc laid on a circle against its closed form and against the
// equilibrium it is the constraint of, fillets against their circles, the way through an
// opening, an end shape's track continued on its own circle, and the fit of a constraint to a
// track against the laying it starts from.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "body/centre_line.h"
#include "core/units.h"
#include "geometry/collision_world.h"
#include "planning/passages/arc_track.h"
#include "planning/passages/end_track.h"
#include "planning/passages/opening_track.h"
#include "planning/passages/track_fit.h"
#include "planning/planning_context.h"

namespace defvol {
namespace {

using Eigen::Vector3d;

/// The bending scenes' pole: 1.5 × 0.04 × 0.04, 31 × 3 × 3 masses.
LatticeSettings pole() {
  LatticeSettings s;
  s.dims = {31, 3, 3};
  s.spacing = {0.05, 0.02, 0.02};
  s.material = materialFromYoungPoisson(2e6, 0.3).value();
  s.springs.zeta = 0.5;
  return s;
}

struct Fixture {
  Lattice lattice = Lattice::create(pole()).value();
  CollisionWorld world;
  PlanningProblem problem;
  PlannerSettings settings;
  Fixture() {
    problem.object = pole();
    problem.limits.strain = 0.15;
    problem.bounds.constraint_min = {-2, -2, -2, -kPi, -kPi / 2};
    problem.bounds.constraint_max = {2, 2, 2, kPi, kPi / 2};
    problem.bounds.position_min = Vector3d::Constant(-5);
    problem.bounds.position_max = Vector3d::Constant(5);
  }
};

ArcTrack circle(double kappa, int normal_axis) {
  ArcTrack t;
  t.p = {0.3, -0.2, 0.5};
  t.t = Vector3d(1, 2, 0.5).normalized();
  t.n = t.t.unitOrthogonal();
  t.kappa = kappa;
  t.normal_axis = normal_axis;
  return t;
}

// Face B of the arc's constraint, placed at the pose onArc gives, is the circle's point a
// length further on, facing along the circle; face A's is at its own arc length.
TEST(ArcTrack, PutsBothFacesOnTheCircleAlongIt) {
  const double L = 1.5;
  for (const int axis : {1, 2}) {
    for (const double kappa : {0.0, 0.7, 2.1, 3.9}) {
      const ArcTrack track = circle(kappa, axis);
      for (const double sigma : {-1.2, -0.3, 0.4}) {
        const Configuration c = onArc(track, sigma, L);
        EXPECT_LT((c.pose.translation() - track.at(sigma)).norm(), 1e-12);
        EXPECT_LT((c.pose.linear().col(0) - track.tangent(sigma)).norm(), 1e-12);
        // The plane's normal is face A's z (bending towards +y) or −y (bending towards +z).
        EXPECT_NEAR(c.pose.linear().col(axis).dot(track.n), axis == 2 ? 1.0 : -1.0, 1e-12);
        EXPECT_LT((c.pose * c.constraint.centre() - track.at(sigma + L)).norm(), 1e-12)
            << "kappa " << kappa << " axis " << axis;
        EXPECT_LT((c.pose.linear() * c.constraint.axis() - track.tangent(sigma + L)).norm(), 1e-12);
      }
      // The circle: every point R from the centre, p on it.
      if (kappa > 0.0) {
        const Vector3d centre = track.p + track.n.cross(track.t) / kappa;
        for (const double s : {-2.0, 0.0, 1.0, 5.0})
          EXPECT_NEAR((track.at(s) - centre).norm(), 1.0 / kappa, 1e-12);
      }
    }
  }
}

// A rod clamped at the ends of a circular arc with the arc's tangents is in equilibrium as that
// arc (constant moment, no end force): the minimized centre line stays on the circle to within
// the lattice's stretch and the discretization of its section, here under 1 % of the radius.
TEST(ArcTrack, TheArcsConstraintHoldsThePipeOnTheArc) {
  Fixture f;
  PlanningContext ctx(f.lattice, f.problem, f.world, f.settings);
  for (const double kappa : {1.0, 2.0, 2.8}) {
    const ArcTrack track = circle(kappa, 2);
    const Configuration c = onArc(track, -0.75, f.lattice.length());
    const Deformation& d = ctx.deformation(c.constraint);
    ASSERT_TRUE(d.valid()) << toString(d.verdict);
    const Eigen::MatrixX3d centre = centreLine(f.lattice, d.shape);
    const Vector3d middle = track.p + track.n.cross(track.t) / kappa;
    double worst = 0.0;
    for (Eigen::Index i = 0; i < centre.rows(); ++i) {
      const Vector3d q = c.pose * Vector3d(centre.row(i).transpose());
      worst = std::max(worst, std::abs((q - middle).norm() - 1.0 / kappa));
      worst = std::max(worst, std::abs((q - middle).dot(track.n)));
    }
    EXPECT_LT(worst, 0.01 / kappa) << "kappa " << kappa;
  }
}

// Each corner becomes an arc of the radius asked (where the segments leave room), tangent to
// both segments: the points of the fillet are r from its centre and the polyline keeps its
// end points.
TEST(OpeningTrack, FilletsAreCircularArcsTangentToTheirSegments) {
  const std::vector<Vector3d> corners{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 1}};
  const double r = 0.2;
  const std::vector<Vector3d> out = filleted(corners, r, 0.01);
  EXPECT_EQ(out.front(), corners.front());
  EXPECT_EQ(out.back(), corners.back());
  // The first corner turns 90°: its fillet's centre is (0.8, 0.2, 0).
  const Vector3d centre(0.8, 0.2, 0);
  int on_fillet = 0;
  for (const Vector3d& q : out)
    if (q.x() > 0.8 - 1e-12 && q.y() < 0.2 + 1e-12 && q.z() == 0.0) {
      EXPECT_NEAR((q - centre).norm(), r, 1e-12);
      ++on_fillet;
    }
  EXPECT_GE(on_fillet, 30);  // r π/2 / 0.01 pieces
  // No turn between consecutive pieces sharper than the fillet's.
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    const Vector3d a = (out[i] - out[i - 1]).normalized(), b = (out[i + 1] - out[i]).normalized();
    const double turn = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    EXPECT_LE(turn / std::min((out[i] - out[i - 1]).norm(), (out[i + 1] - out[i]).norm()),
              1.0 / (0.5 * r) + 1e-9);
  }
}

// The way from one room's line into the next through a window: it passes the window's centre
// along its axis, starts on the start's line and ends on the goal's.
TEST(OpeningTrack, RunsAlongTheLinesAndThroughTheOpening) {
  const Line south{{0, -0.45, 0.4}, {1, 0, 0}}, north{{0, 0.45, 0.4}, {1, 0, 0}};
  const Vector3d p(0, 0, 0.4), t(0, 1, 0);
  const std::optional<Track> track = openingTrack(south, p, t, north, 0.3, 1.0, 1.0, 1.5);
  ASSERT_TRUE(track);
  const Corridor& c = track->curve;
  EXPECT_LT((c.at(c.project(p)) - p).norm(), 1e-9);
  EXPECT_LT(std::abs(c.tangent(c.project(p), 0.01).dot(t) - 1.0), 1e-6);
  EXPECT_NEAR(c.points().front().y(), -0.45, 1e-12);
  EXPECT_NEAR(c.points().back().y(), 0.45, 1e-12);
  EXPECT_NEAR(c.points().front().x(), -1.0, 1e-12);
  EXPECT_NEAR(c.points().back().x(), 1.0, 1e-12);
  // Travelled the other way through the window, the corners would run backwards: none.
  EXPECT_FALSE(openingTrack(south, p, -t, north, 0.3, 1.0, 1.0, 1.5));
}

// A window's axis a millimetre off the start's line (a corridor's point is never exactly on
// it) makes no corner a millimetre long: the track still turns on fillets of the radius asked
// for, not square (pole_rooms' tracks did, and every pipe laid on them was folded).
TEST(OpeningTrack, AnAxisNearlyMeetingALineSharesItsCorner) {
  const Line south{{0, -0.45, 0.4}, {1, 0, 0}}, north{{0, 0.45, 0.4}, {1, 0, 0}};
  const double radius = 0.3;
  for (const double off : {0.0, 0.001, 0.01}) {
    const std::optional<Track> track =
        openingTrack(south, {off, 0, 0.4}, {0, 1, 0}, north, radius, 1.0, 1.0, 1.5);
    ASSERT_TRUE(track);
    const std::vector<Vector3d>& q = track->curve.points();
    double sharpest = 0.0;  // the turn between neighbouring pieces over their mean length
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
      const Vector3d a = q[i] - q[i - 1], b = q[i + 1] - q[i];
      const double turn = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
      sharpest = std::max(sharpest, turn / (0.5 * (a.norm() + b.norm())));
    }
    // A polyline on a circle turns by its chord's angle: 1/r to a percent at these pieces.
    EXPECT_LT(sharpest, 1.01 / radius) << "axis " << off << " m off the line";
  }
}

// An end shape bent on a circle (a rod on a coil's axis) has its track go on round the same
// circle beyond both faces when curved, and straight along the faces' axes when straight.
TEST(EndTrack, ACurvedExtensionStaysOnTheEndShapesCircle) {
  const double R = 0.5, L = 0.8;
  Eigen::MatrixX3d centre(17, 3);
  for (int i = 0; i < 17; ++i) {
    const double a = (0.3 + L * i / 16.0) / R;
    centre.row(i) << R * std::cos(a), R * std::sin(a), 0.3;
  }
  const auto tangentAt = [&](double a) { return Vector3d(-std::sin(a), std::cos(a), 0); };
  const Vector3d axis_a = tangentAt(0.3 / R), axis_b = tangentAt((0.3 + L) / R);
  const Track curved = endTrack(centre, axis_a, axis_b, 0.6, Extension::kCurved);
  for (const Vector3d& q : curved.curve.points())
    EXPECT_NEAR(std::hypot(q.x(), q.y()), R, 1e-3);  // the three points' circle, to round-off
  EXPECT_NEAR(curved.length, L, 1e-3);               // chords of the arc
  EXPECT_LT((curved.curve.at(curved.a) - Vector3d(centre.row(0).transpose())).norm(), 1e-12);
  const Track straight = endTrack(centre, axis_a, axis_b, 0.6, Extension::kStraight);
  const Vector3d first = straight.curve.points().front();
  EXPECT_LT((first - (Vector3d(centre.row(0).transpose()) - 0.6 * axis_a)).norm(), 1e-12);
}

// Laid on an S-shaped track with its ends' tangents, the pipe's elastic shape cuts the track's
// bends; the fitted constraint and face A's offset and tilt across the pipe bring its centre line
// closer to the track, face A at the laying's arc length and roll. (An S of two 0.45 m fillets
// has no elastic shape on it: with face A held the fit gained a tenth, 0.0616 to 0.0558 m; with
// it moved across, 0.0553; 5 % is the bar.)
TEST(TrackFit, BringsTheCentreLineCloserToTheTrackThanTheLaying) {
  Fixture f;
  PlanningContext ctx(f.lattice, f.problem, f.world, f.settings);
  const Line from{{0, -0.45, 0.4}, {1, 0, 0}}, to{{0, 0.45, 0.4}, {1, 0, 0}};
  const std::optional<Track> track =
      openingTrack(from, {0, 0, 0.4}, {0, 1, 0}, to, 0.45, 1.0, 1.0, f.lattice.length());
  ASSERT_TRUE(track);
  const double sigma = 0.6;  // the pipe over both bends
  const Configuration laid = followTrack(*track, Eigen::Isometry3d::Identity(), {sigma}, 0.025)[0];
  const Deformation& d = ctx.deformation(laid.constraint);
  ASSERT_TRUE(d.valid());
  const auto rms = [&](const Positions& X, const Eigen::Isometry3d& pose) {
    const Eigen::MatrixX3d c = centreLine(f.lattice, X);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < c.rows(); ++i)
      sum += (pose * Vector3d(c.row(i).transpose()) -
              track->curve.at(sigma + i * f.lattice.spacing()[0]))
                 .squaredNorm();
    return std::sqrt(sum / static_cast<double>(c.rows()));
  };
  const double before = rms(d.shape, laid.pose);
  const std::optional<TrackFit> fit = fitToCurve(
      ctx, track->curve, sigma, laid, d, [](const TrackFit&) { return true; }, 8);
  ASSERT_TRUE(fit);
  EXPECT_TRUE(fit->deformation.valid());
  const Eigen::Isometry3d& pose = fit->configuration.pose;
  EXPECT_NEAR(fit->rms, rms(fit->deformation.shape, pose), 1e-12);
  EXPECT_LT(fit->rms, 0.95 * before) << "laid " << before;
  // Not slid along the pipe, not rolled about it: face A's z axis keeps no component along the
  // laying's y (the tilts are about y, then z).
  const Vector3d moved = pose.translation() - laid.pose.translation();
  EXPECT_NEAR(moved.dot(laid.pose.linear().col(0)), 0.0, 1e-12);
  EXPECT_NEAR((laid.pose.linear().transpose() * pose.linear()).col(2).y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace defvol
