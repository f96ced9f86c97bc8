#include "planning/passages/passage_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "body/centre_line.h"
#include "core/units.h"
#include "planning/passages/free_space_probe.h"
#include "planning/passages/track_fit.h"

namespace defvol {

namespace {

/// Face A's arc length runs from a quarter of the length before face B reaches the opening to a
/// quarter after face A has left it: the pass's ends are clear of the opening on either side.
/// An end track runs on as far past its end shape.
constexpr double kOvershoot = 0.25;
/// States per length of travel along a circle or a track: a sixteenth of the length apart.
/// Rigid edges between them are checked by conservative advancement, so the spacing sets how
/// closely the chain follows the circle (the chord of a step misses it by R δ²/8, under a
/// millimetre for the suite's bends), not how finely it is checked.
constexpr double kStatesPerLength = 16.0;
/// Fits in a row that were not free after which a track's states are taken as laid.
constexpr int kFitsInVain = 3;
/// States of a sideways pass through the opening.
constexpr int kStatesAcross = 17;

/// A unit vector square to the unit t, at a uniform angle about it.
Eigen::Vector3d squareTo(const Eigen::Vector3d& t, ompl::RNG& rng) {
  const Eigen::Vector3d u = t.unitOrthogonal();
  const double angle = rng.uniformReal(-kPi, kPi);
  return std::cos(angle) * u + std::sin(angle) * t.cross(u);
}

/// The middle of the stretch of the route around s that is about as narrow as s (within a
/// quarter more room): a circle tangent to the route there passes a thick wall's tunnel
/// symmetrically, where one tangent at the tunnel's mouth would barely reach the far side.
double middleOfNarrowing(const Corridor& corridor, double s) {
  const double limit = 1.25 * corridor.room(s);
  const size_t last = corridor.points().size() - 1;
  size_t lo = corridor.pointNear(s), hi = lo;
  while (lo > 0 && corridor.room(corridor.arcAt(lo - 1)) <= limit)
    --lo;
  while (hi < last && corridor.room(corridor.arcAt(hi + 1)) <= limit)
    ++hi;
  return 0.5 * (corridor.arcAt(lo) + corridor.arcAt(hi));
}

/// Within 5 % of each range's span beyond it.
bool nearlyInside(const Bounds& bounds, const PipeConstraint& c) {
  const PipeConstraint in = bounds.clamp(c);
  const double v[5] = {c.x, c.y, c.z, c.theta, c.phi};
  const double w[5] = {in.x, in.y, in.z, in.theta, in.phi};
  for (std::size_t d = 0; d < 5; ++d)
    if (std::abs(v[d] - w[d]) > 0.05 * (bounds.constraint_max[d] - bounds.constraint_min[d]))
      return false;
  return true;
}

/// The pose that puts a shape's middle `own` (in its face A's frame) on `at` along its tangent,
/// turned as little as it can be from `near`.
Eigen::Isometry3d centredOn(const PassageSampler::Middle& own, const PassageSampler::Middle& at,
                            const Eigen::Isometry3d& near) {
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(near.linear() * own.tangent, at.tangent)
          .toRotationMatrix() *
      near.linear();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = R;
  pose.translation() = at.point - R * own.point;
  return pose;
}

}  // namespace

double curvatureLimit(const ShapeLimits& limits, double length, double half_depth) {
  const double full_turn = 0.9 * 2.0 * kPi / length;
  return std::min({limits.curvature, limits.strain / std::max(half_depth, 1e-9), full_turn});
}

PassageSampler::PassageSampler(const CorridorGuide& guide, PlanningContext& ctx,
                               PassageCounts& counts, std::uint32_t seed)
    : guide_(guide), ctx_(ctx), counts_(counts), length_(ctx.lattice().length()) {
  rng_.setLocalSeed(seed);
  const Positions& rest = ctx.lattice().rest();
  extent_ = rest.colwise().maxCoeff().transpose() - rest.colwise().minCoeff().transpose();
  queueEndTracks();
}

void PassageSampler::queueOpeningTracks(const Line& start, const Line& goal) {
  // Through the narrowest point of the first route, the way the corridor search found best.
  const Corridor& corridor = guide_.routes.front().corridor;
  std::size_t narrowest = 0;
  for (std::size_t i = 1; i < corridor.points().size(); ++i)
    if (corridor.room(corridor.arcAt(i)) < corridor.room(corridor.arcAt(narrowest)))
      narrowest = i;
  const double s = middleOfNarrowing(corridor, corridor.arcAt(narrowest));
  const Eigen::Vector3d p = corridor.at(s);
  const Eigen::Vector3d t = corridor.tangent(s, 0.1 * length_);
  // Fillets at half the sharpest bend the limits allow: the elastic shape laid on the track
  // cuts its corners, and the fit to the track (track_fit.h) needs room to pull it back.
  const double half_depth = 0.5 * std::max(extent_.y(), extent_.z());
  const double radius = 2.0 / curvatureLimit(ctx_.problem().limits, length_, half_depth);
  const double reach = (1.0 + kOvershoot) * length_;
  for (const double a : {1.0, -1.0}) {
    for (const double b : {1.0, -1.0}) {
      const Line from{start.point, a * start.direction}, to{goal.point, b * goal.direction};
      const std::optional<Track> track =
          openingTrack(from, p, t, to, radius, reach, reach, length_);
      if (!track)
        continue;
      const Track& kept = tracks_.emplace_back(*track);
      const double last = kept.curve.length() - length_;
      const int steps = static_cast<int>(std::ceil(last / length_ * kStatesPerLength));
      rows_.push_back({&kept, {}, false, {}});
      // From face A at the track's start: trackArcs gives a + (to − a) k / steps, k ≥ 1.
      std::vector<double> arcs{0.0};
      for (const double arc : trackArcs(kept, last, steps))
        arcs.push_back(arc);
      queued_.push_back({rows_.size() - 1, std::move(arcs), ctx_.problem().start.pose, 1, true});
    }
  }
}

void PassageSampler::queueEndTracks() {
  const Lattice& lattice = ctx_.lattice();
  const double extension = (1.0 + kOvershoot) * length_;
  const int steps = static_cast<int>(std::ceil((1.0 + kOvershoot) * kStatesPerLength));
  std::vector<Line> lines;
  for (const Configuration* end : {&ctx_.problem().goal, &ctx_.problem().start}) {
    const Deformation& d = ctx_.deformation(end->constraint);
    if (!d.valid())
      return;
    const Eigen::MatrixX3d local = centreLine(lattice, d.shape);
    Eigen::MatrixX3d world(local.rows(), 3);
    for (Eigen::Index i = 0; i < local.rows(); ++i)
      world.row(i) = (end->pose * Eigen::Vector3d(local.row(i).transpose())).transpose();
    const Eigen::Vector3d chord = world.row(world.rows() - 1) - world.row(0);
    lines.push_back({world.colwise().mean().transpose(), chord.normalized()});
    const Eigen::Vector3d axis_a = end->pose.linear().col(0);
    const Eigen::Vector3d axis_b = end->pose.linear() * end->constraint.axis();
    for (const Extension how : {Extension::kStraight, Extension::kCurved}) {
      const Track& track = tracks_.emplace_back(endTrack(world, axis_a, axis_b, extension, how));
      // Out through face A's side (the way it was fed in), then through face B's.
      for (const double to : {track.a - extension, track.a + (1.0 + kOvershoot) * track.length}) {
        rows_.push_back({&track, {}, false, {}});
        // Into the goal the way it is fed (face A's side) first, then the way through the
        // opening, then out of the start, and last out through face B's side.
        const int rank = to < track.a ? (end == &ctx_.problem().goal ? 0 : 2) : 3;
        queued_.push_back({rows_.size() - 1, trackArcs(track, to, steps), end->pose, rank});
      }
    }
  }
  queueOpeningTracks(lines[1], lines[0]);
  std::stable_sort(queued_.begin(), queued_.end(),
                   [](const Queued& a, const Queued& b) { return a.rank < b.rank; });
}

PassageSampler::Pass PassageSampler::drawPass() {
  // One number per statement, in a fixed order (sampling_draws.h): the same seed, the same
  // passages under any compiler.
  const auto n_routes = static_cast<int>(guide_.routes.size());
  const int r = n_routes == 1 ? 0 : rng_.uniformInt(0, n_routes - 1);
  const CorridorGuide::Route& route = guide_.routes[static_cast<size_t>(r)];
  const double v = rng_.uniform01();
  const double u = rng_.uniform01();
  const double s = middleOfNarrowing(route.corridor, route.corridor.narrowArc(u, v));
  const Eigen::Vector3d p = route.corridor.at(s);
  const Eigen::Vector3d t = route.corridor.tangent(s, 0.1 * length_);
  const Eigen::Vector3d* across = route.acrossAt(s);

  const double wide = std::max(extent_.y(), extent_.z());
  const double thin = std::min(extent_.y(), extent_.z());
  const bool flat = wide >= 2.0 * thin;
  Pass pass;
  pass.round = rng_.uniform01() < (flat ? 0.5 : 0.8);
  // A flat section bends about its width; a compact one either way.
  const int wide_axis = extent_.y() >= extent_.z() ? 1 : 2;
  const int other = rng_.uniform01() < 0.5 ? 1 : 2;
  ArcTrack& track = pass.track;
  track.normal_axis = flat ? wide_axis : other;
  const double half_depth = 0.5 * (track.normal_axis == 2 ? extent_.y() : extent_.z());
  const double kappa_max = curvatureLimit(ctx_.problem().limits, length_, half_depth);
  const double kappa_draw = rng_.uniform01();
  track.kappa = kappa_draw * kappa_max;
  const double sign = rng_.uniform01() < 0.5 ? 1.0 : -1.0;
  const Eigen::Vector3d random_square = squareTo(t, rng_);
  const bool in_roomiest_plane = rng_.uniform01() < 0.5;
  if (pass.round) {
    // Round the circle through p along the route; a flat section's width along the opening; a
    // compact one's, half the time, in the plane where its circle has most room either side.
    track.p = p;
    track.t = t;
    track.n = sign * (flat && across ? *across : random_square);
    if (!flat && in_roomiest_plane && track.kappa > 0.0)
      track.n = roomiestNormal(ctx_.world(), track, length_,
                               0.5 * wide + ctx_.problem().clearance + 1e-3 * length_);
    pass.from = -(1.0 + kOvershoot) * length_;
    pass.to = kOvershoot * length_;
    return pass;
  }
  // Sideways: the arc in the opening's plane, its chord along the opening's long axis and its
  // sagitta centred on p, moved along the route through it.
  // The opening measured from p: the arc's chord along its long axis, its sagitta along the
  // short one, centred in it, and the curvature drawn among those whose arc fits both (a plate
  // bent just enough for its chord to pass, not so much that its sagitta does not).
  const Opening opening = measureOpening(ctx_.world(), p, t, length_);
  track.n = sign * t;
  track.t = opening.long_axis;
  const Eigen::Vector3d inward = track.n.cross(track.t);
  const double depth = 2.0 * half_depth + 2.0 * ctx_.problem().clearance;
  if (const auto fits =
          fittingCurvatures(length_, opening.width - depth, opening.height - depth, kappa_max))
    track.kappa = fits->first + kappa_draw * (fits->second - fits->first);
  const double sagitta =
      track.kappa > 0.0 ? (1.0 - std::cos(0.5 * track.kappa * length_)) / track.kappa : 0.0;
  // The sagitta's middle at the opening's centre, whichever way the arc bulges.
  track.p = opening.centre - 0.5 * sagitta * inward;
  const double through =
      0.75 * (track.normal_axis == 2 ? extent_.z() : extent_.y()) + 0.1 * length_;
  pass.from = -through;
  pass.to = through;
  return pass;
}

Configuration PassageSampler::laid(const Row& row, double param,
                                   const Eigen::Isometry3d& previous) const {
  if (row.track)
    return followTrack(*row.track, previous, {param}, 0.5 * ctx_.lattice().spacing()[0]).front();
  if (row.unbend) {
    ArcTrack middle = row.middle;
    middle.kappa = param;
    return onArc(middle, -0.5 * length_, length_);
  }
  // One constraint for every state of a pass, so that their edges are rigid motions (the
  // poses' round-off differs from state to state; the constraint must not).
  const Pass& pass = row.pass;
  Configuration cfg;
  if (pass.round) {
    cfg = onArc(pass.track, param, length_);
  } else {
    cfg = onArc(pass.track, -0.5 * length_, length_);
    cfg.pose.translation() += param * pass.track.n;
  }
  cfg.constraint = arcConstraint(pass.track.kappa, length_, pass.track.normal_axis);
  return cfg;
}

bool PassageSampler::makeFree(Configuration& cfg, const Track* track, double arc,
                              const Configuration* near, bool fit_anyway) {
  const Bounds& bounds = ctx_.problem().bounds;
  const auto placed = [&](const Configuration& c) {
    return ctx_.problem().anchored() || bounds.contains(Eigen::Vector3d(c.pose.translation()));
  };
  if (!placed(cfg))
    return false;
  // A track laid just past the constraint's bounds (a long S puts face B a little further
  // aside than the bounds allow) is fitted from the nearest constraint inside them, and kept
  // only as fitted; one laid far past them is not (end_on_hole's end tracks fitted a hundred
  // such states, and doubled its time, for none that helped).
  const bool inside = bounds.contains(cfg.constraint);
  if (!inside && (!track || !nearlyInside(bounds, cfg.constraint)))
    return false;
  if (!inside) {
    cfg.constraint = bounds.clamp(cfg.constraint);
    fit_anyway = true;
  }
  const Deformation& d = ctx_.deformation(cfg.constraint);
  const bool laid_free = inside && d.valid() && ctx_.collisionFree(d.shape, cfg.pose);
  const auto keepLaid = [&] {
    if (laid_free)
      ctx_.markNode(cfg.constraint);
    return laid_free;
  };
  if ((laid_free && !fit_anyway) || !track || !d.valid())
    return keepLaid();
  ++counts_.fitted;
  const auto free = [&](const TrackFit& fit) {
    return placed(fit.configuration) &&
           ctx_.collisionFree(fit.deformation.shape, fit.configuration.pose);
  };
  // From the laying, its equilibrium continued from the state before where there is one (an S
  // pressed between its faces has mirror equilibria, bowed up or down, and a shape solved
  // afresh may take the other: the motion between neighbours then snaps); or where the
  // laying's fit is not free, from the state before (a small motion away).
  Deformation continued;
  const Deformation* from = &d;
  if (near) {
    continued = ctx_.solve(cfg.constraint, ctx_.deformation(near->constraint).shape);
    if (continued.valid())
      from = &continued;
  }
  std::optional<TrackFit> fit = fitToCurve(ctx_, track->curve, arc, cfg, *from, free);
  if (!fit && near) {
    const Deformation& near_shape = ctx_.deformation(near->constraint);
    fit = fitToCurve(ctx_, track->curve, arc, {near->constraint, cfg.pose}, near_shape, free);
  }
  if (!fit || !free(*fit))
    return keepLaid();
  ++counts_.fitted_free;
  cfg = fit->configuration;
  ctx_.remember(cfg.constraint, std::move(fit->deformation));
  ctx_.markNode(cfg.constraint);
  return true;
}

bool PassageSampler::creep(std::size_t row, PassageRun& run, double to) {
  constexpr int kCreepSteps = 4;
  const double from = run.params.back();
  for (int j = 1; j <= kCreepSteps; ++j) {
    const double param = from + (to - from) * j / kCreepSteps;
    Configuration cfg = laid(rows_[row], param, run.states.back().pose);
    ++counts_.states;
    ++counts_.crept;
    const Configuration near = run.states.back();
    if (!makeFree(cfg, rows_[row].track, param, &near, true))
      return false;
    ++counts_.states_free;
    run.states.push_back(cfg);
    run.params.push_back(param);
  }
  return true;
}

std::vector<PassageRun> PassageSampler::freeRuns(std::size_t row, const std::vector<double>& params,
                                                 const Eigen::Isometry3d& first_previous) {
  std::vector<PassageRun> runs;
  PassageRun run;
  run.row = row;
  const auto close = [&] {
    if (run.states.size() >= 2)
      runs.push_back(std::move(run));
    run = PassageRun{};
    run.row = row;
  };
  const Track* track = rows_[row].track;
  std::vector<Configuration> laying;
  Eigen::Isometry3d previous = first_previous;
  for (const double param : params)
    previous = laying.emplace_back(laid(rows_[row], param, previous)).pose;
  // Where a track's laying is not free, the states around are fitted too, free or not: a fitted
  // state next to one merely laid is another family of shapes, and the motion between them
  // leaves the track.
  std::size_t fit_from = laying.size(), fit_to = 0;
  for (std::size_t k = 0; track && k < laying.size(); ++k) {
    const Configuration& c = laying[k];
    if (!ctx_.problem().bounds.contains(c.constraint))
      continue;
    const Deformation& d = ctx_.deformation(c.constraint);
    if (d.valid() && !ctx_.collisionFree(d.shape, c.pose)) {
      fit_from = std::min(fit_from, k == 0 ? 0 : k - 1);
      fit_to = std::max(fit_to, k + 1);
    }
  }
  int fits_in_vain = 0;
  for (std::size_t k = 0; k < laying.size(); ++k) {
    Configuration cfg = laying[k];
    const double param = params[k];
    ++counts_.states;
    const Configuration* near = run.states.empty() ? nullptr : &run.states.back();
    // A fit costs tens of minimizations: after kFitsInVain fits in a row none of which was free,
    // the track is taken as it is laid (on the suite's scenes a track through a wall fitted
    // a hundred states for four free ones and slowed joggle_wall by a third).
    const long fitted = counts_.fitted, fitted_free = counts_.fitted_free;
    const Track* fit_to_track = fits_in_vain < kFitsInVain ? track : nullptr;
    const bool free = makeFree(cfg, fit_to_track, param, near, k >= fit_from && k <= fit_to);
    if (counts_.fitted_free > fitted_free)
      fits_in_vain = 0;
    else if (counts_.fitted > fitted)
      ++fits_in_vain;
    if (!free) {
      // A fit that lost its way between neighbours (another family of shapes, or none free)
      // is followed again in quarter steps from the last free state, each fitted from the one
      // before: the run goes on where the shape changes fast.
      if (!(track && fits_in_vain < kFitsInVain && !run.states.empty() && creep(row, run, param)))
        close();
      continue;
    }
    ++counts_.states_free;
    run.states.push_back(cfg);
    run.params.push_back(param);
  }
  close();
  counts_.runs += static_cast<long>(runs.size());
  return runs;
}

PassageSampler::Middle PassageSampler::middleOf(const Configuration& c) {
  const Eigen::MatrixX3d line = centreLine(ctx_.lattice(), ctx_.deformation(c.constraint).shape);
  const Eigen::Index m = line.rows() / 2;
  Middle out;
  out.point = c.pose * Eigen::Vector3d(line.row(m).transpose());
  out.tangent = c.pose.linear() * Eigen::Vector3d(line.row(m + 1) - line.row(m - 1)).normalized();
  return out;
}

std::vector<PassageRun> PassageSampler::relaxEnds(const std::vector<PassageRun>& runs, bool fronts,
                                                  bool as_lies) {
  std::vector<PassageRun> out;
  const Bounds& bounds = ctx_.problem().bounds;
  const std::array<const Configuration*, 2> shapes{&ctx_.problem().start, &ctx_.problem().goal};
  std::array<Eigen::Isometry3d, 2> b_shape_inverse;
  std::array<Middle, 2> own;  // each end shape's middle in its face A's frame
  for (std::size_t i = 0; i < 2; ++i) {
    b_shape_inverse[i] = shapes[i]->constraint.faceB().inverse();
    own[i] = middleOf({shapes[i]->constraint, Eigen::Isometry3d::Identity()});
  }
  for (const PassageRun& run : runs) {
    for (const Configuration* end : {&run.states.front(), &run.states.back()}) {
      if (!fronts && end == &run.states.front())
        continue;
      const Eigen::Isometry3d b_end = end->pose * end->constraint.faceB();
      // The run end's middle slid along its tangent to the middle of the free stretch there.
      Middle middle = middleOf(*end);
      middle.point += 0.5 *
                      (reachFrom(ctx_.world(), middle.point, middle.tangent, length_) -
                       reachFrom(ctx_.world(), middle.point, -middle.tangent, length_)) *
                      middle.tangent;
      for (std::size_t i = 0; i < 2; ++i) {
        const Deformation& d = ctx_.deformation(shapes[i]->constraint);
        // Face A where the run's end has it, face B, or the middle on its middle slid to where
        // the way is free both sides (a bent pole whose tail is at a wall straightens away
        // from it); or the end shape as it lies, moved so that the face that leads at that end
        // (face A at a run's first state, face B at its last) is where the run's end has it (a
        // pole through a window with its front at the far wall, turned off the goal's line,
        // straightens onto the goal's line from the front: placed with B's own frame, its tail
        // is in the wall).
        std::vector<Eigen::Isometry3d> poses{end->pose, b_end * b_shape_inverse[i],
                                             centredOn(own[i], middle, end->pose)};
        Eigen::Isometry3d lying = shapes[i]->pose;
        const bool leads_a = end == &run.states.front();
        lying.translation() =
            leads_a ? end->pose.translation()
                    : Eigen::Vector3d(b_end.translation() -
                                      lying.linear() * shapes[i]->constraint.centre());
        if (as_lies && std::none_of(poses.begin(), poses.end(), [&](const Eigen::Isometry3d& q) {
              return nearlySame(q, lying);
            }))
          poses.push_back(lying);
        for (const Eigen::Isometry3d& pose : poses) {
          ++counts_.states;
          if (!d.valid() || !bounds.contains(Eigen::Vector3d(pose.translation())) ||
              !ctx_.collisionFree(d.shape, pose))
            continue;
          ++counts_.states_free;
          ++counts_.relaxed;
          PassageRun pair;
          pair.row = PassageRun::kNoRow;
          pair.states = {*end, {shapes[i]->constraint, pose}};
          pair.params = {0.0, 1.0};
          out.push_back(std::move(pair));
        }
      }
    }
  }
  return out;
}

std::vector<PassageRun> PassageSampler::heldEnds(std::size_t row, const std::vector<double>& params,
                                                 const std::vector<PassageRun>& runs) {
  constexpr int kHeldSteps = 4;
  constexpr double kStraightTurn = 10.0 * kDegree;  // between the faces' axes
  std::vector<PassageRun> out;
  if (params.size() < 2)
    return out;
  const double step = params[1] - params[0];
  for (const PassageRun& run : runs) {
    for (const bool front : {true, false}) {
      const double param = front ? run.params.front() : run.params.back();
      if (param == params.front() || param == params.back())
        continue;
      // A pipe that lies (nearly) straight there would only be pressed together.
      const Configuration& end = front ? run.states.front() : run.states.back();
      if (end.constraint.axis().x() > std::cos(kStraightTurn))
        continue;
      // On past the run's end the leading face is the one that met the wall: it stays, and
      // the other goes on along the track.
      const double towards = front ? -step : step;
      const bool hold_a = towards < 0.0;
      PassageRun ext;
      ext.row = PassageRun::kNoRow;
      ext.states.push_back(front ? run.states.front() : run.states.back());
      ext.params.push_back(0.0);
      const Configuration held = ext.states.front();
      const Eigen::Isometry3d held_b = held.pose * held.constraint.faceB();
      Eigen::Isometry3d previous = held.pose;
      for (int j = 1; j <= kHeldSteps; ++j) {
        const Configuration on = laid(rows_[row], param + j * towards, previous);
        previous = on.pose;
        Configuration cfg;
        cfg.pose = hold_a ? held.pose : on.pose;
        cfg.constraint = hold_a
                             ? PipeConstraint::between(held.pose, on.pose * on.constraint.faceB())
                             : PipeConstraint::between(on.pose, held_b);
        ++counts_.states;
        if (!followsFrom(cfg, ext.states.back()))
          break;
        ++counts_.states_free;
        ++counts_.held;
        ext.states.push_back(cfg);
        ext.params.push_back(j);
      }
      if (ext.states.size() >= 2)
        out.push_back(std::move(ext));
    }
  }
  return out;
}

bool PassageSampler::followsFrom(const Configuration& cfg, const Configuration& before) {
  const Bounds& bounds = ctx_.problem().bounds;
  if (!bounds.contains(cfg.constraint) || !bounds.contains(Eigen::Vector3d(cfg.pose.translation())))
    return false;
  // Continued from the state before where that converges (the row stays on one branch of
  // equilibria), else minimized afresh (a step of a tenth of the length and 16 degrees for
  // face B inverts cells near it when Newton starts from the state before).
  Deformation d = ctx_.solve(cfg.constraint, ctx_.deformation(before.constraint).shape);
  if (!d.valid())
    d = ctx_.deformation(cfg.constraint);
  if (!d.valid() || !ctx_.collisionFree(d.shape, cfg.pose))
    return false;
  ctx_.remember(cfg.constraint, std::move(d));
  ctx_.markNode(cfg.constraint);
  return true;
}

std::optional<Configuration> PassageSampler::between(const PassageRun& run, std::size_t k,
                                                     double f) {
  if (run.row == PassageRun::kNoRow)
    return std::nullopt;
  const double param = run.params[k] + f * (run.params[k + 1] - run.params[k]);
  const Row& row = rows_[run.row];
  Configuration cfg = laid(row, param, run.states[k].pose);
  ++counts_.states;
  ++counts_.between;
  if (!makeFree(cfg, row.track, param, &run.states[k], false))
    return std::nullopt;
  ++counts_.states_free;
  return cfg;
}

std::vector<PassageRun> PassageSampler::next() {
  if (!queued_.empty()) {
    // The tracks first, one a call, likeliest first (queueEndTracks' order): a roadmap that
    // finds its path meanwhile has paid for no more of them.
    const Queued q = std::move(queued_.front());
    queued_.erase(queued_.begin());
    ++counts_.proposed;
    ++counts_.tracks;
    std::vector<PassageRun> runs = freeRuns(q.row, q.arcs, q.pose);
    std::vector<PassageRun> held;
    if (q.through)
      held = heldEnds(q.row, q.arcs, runs);
    for (PassageRun& relaxed : relaxEnds(runs, true, q.through))
      runs.push_back(std::move(relaxed));
    for (PassageRun& relaxed : relaxEnds(held, false, true))
      runs.push_back(std::move(relaxed));
    for (PassageRun& h : held)
      runs.push_back(std::move(h));
    return runs;
  }
  ++counts_.proposed;
  const Pass pass = drawPass();
  const PipeConstraint c = arcConstraint(pass.track.kappa, length_, pass.track.normal_axis);
  if (!ctx_.problem().bounds.contains(c) || !ctx_.deformation(c).valid())
    return {};
  ++counts_.arcs_valid;
  rows_.push_back({nullptr, pass, false, {}});
  const int steps =
      pass.round ? static_cast<int>(std::ceil((pass.to - pass.from) / length_ * kStatesPerLength))
                 : kStatesAcross - 1;
  std::vector<double> params;
  for (int k = 0; k <= steps; ++k)
    params.push_back(pass.from + (pass.to - pass.from) * k / steps);
  std::vector<PassageRun> runs = freeRuns(rows_.size() - 1, params, Eigen::Isometry3d::Identity());
  const std::size_t passed = runs.size();
  for (std::size_t i = 0; i < passed; ++i)
    for (PassageRun& unbent : unbendEnds(pass, runs[i]))
      runs.push_back(std::move(unbent));
  for (PassageRun& relaxed : relaxEnds(runs, true, false))
    runs.push_back(std::move(relaxed));
  return runs;
}

std::vector<PassageRun> PassageSampler::unbendEnds(const Pass& pass, const PassageRun& run) {
  constexpr int kUnbendSteps = 8;
  std::vector<PassageRun> runs;
  if (pass.track.kappa == 0.0)
    return runs;
  for (const bool front : {true, false}) {
    const double param = front ? run.params.front() : run.params.back();
    const Configuration& end = front ? run.states.front() : run.states.back();
    Row row{nullptr, {}, true, pass.track};
    if (pass.round) {
      row.middle.p = pass.track.at(param + 0.5 * length_);
      row.middle.t = pass.track.tangent(param + 0.5 * length_);
    } else {
      row.middle.p = pass.track.p + param * pass.track.n;
    }
    rows_.push_back(row);
    // From the run's own state (the same constraint, the same pose to round-off: then that
    // state exactly, so that the roadmap's chains share it), down to straight.
    std::vector<double> kappas;
    for (int k = 0; k <= kUnbendSteps; ++k)
      kappas.push_back(pass.track.kappa * (kUnbendSteps - k) / kUnbendSteps);
    for (PassageRun& r : freeRuns(rows_.size() - 1, kappas, Eigen::Isometry3d::Identity())) {
      Configuration& first = r.states.front();
      if (r.params.front() == kappas.front() && nearlySame(first.constraint, end.constraint) &&
          nearlySame(first.pose, end.pose))
        first = end;
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

}  // namespace defvol
