#include "planning/quasi_static_prm.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/datastructures/PDF.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/ConnectionStrategy.h>
#include <ompl/tools/config/MagicConstants.h>

#include <algorithm>
#include <cassert>
#include <limits>
#include <set>

#include "planning/planning_workers.h"

namespace defvol {

namespace ob = ompl::base;

namespace {

/// Steps of a random bounce motion (PRM's expansion uses 5).
constexpr unsigned kBounceSteps = 5;

}  // namespace

QuasiStaticPRM::QuasiStaticPRM(const ob::SpaceInformationPtr& si, std::uint32_t seed)
    : ompl::geometric::PRM(si, false) {
  setName("QuasiStaticPRM");
  rng_.setLocalSeed(seed);
}

void QuasiStaticPRM::connectSameShape(
    unsigned rigid, std::function<std::array<double, 5>(const ob::State*)> shape) {
  assert(isSetup() && nn_);
  auto nearest =
      std::make_shared<ompl::geometric::KStrategy<Vertex>>(getMaxNearestNeighbors(), nn_);
  setConnectionStrategy(
      [this, nearest, rigid, shape](const Vertex v) -> const std::vector<Vertex>& {
        std::vector<Vertex>& same = by_shape_[shape(stateProperty_[v])];
        // The `rigid` nearest of the same shape, by the space's distance (a linear scan: a shape
        // has at most N placements, plus the states continuations reach with it), first: they are
        // the cheap edges, and when edges within a component are skipped they spare the dear ones.
        std::vector<std::pair<double, Vertex>> candidates;
        for (Vertex u : same)
          candidates.emplace_back(si_->distance(stateProperty_[u], stateProperty_[v]), u);
        const size_t n = std::min<size_t>(rigid, candidates.size());
        std::partial_sort(candidates.begin(), candidates.begin() + static_cast<long>(n),
                          candidates.end());
        neighbours_.clear();
        for (size_t i = 0; i < n; ++i)
          neighbours_.push_back(candidates[i].second);
        for (Vertex u : (*nearest)(v))
          if (std::find(neighbours_.begin(), neighbours_.end(), u) == neighbours_.end() &&
              (max_deforming_edge_ <= 0.0 ||
               si_->distance(stateProperty_[u], stateProperty_[v]) <= max_deforming_edge_))
            neighbours_.push_back(u);
        same.push_back(v);
        return neighbours_;
      });
}

void QuasiStaticPRM::skipSameComponent() {
  // addMilestone unites components after each accepted edge, so a later neighbour already
  // joined through an earlier one is skipped too.
  setConnectionFilter([this](const Vertex& n, const Vertex& m) { return !sameComponent(n, m); });
}

QuasiStaticPRM::Vertex QuasiStaticPRM::addNode(const ob::State* state) {
  if (!isSetup())
    setup();
  return insertMilestone(si_->cloneState(state));
}

QuasiStaticPRM::Vertex QuasiStaticPRM::insertMilestone(ob::State* state) {
  std::vector<std::pair<Vertex, Vertex>> edges;
  const Vertex m = addVertex(state, edges);
  connectInOrder(edges, [] { return false; });
  return m;
}

QuasiStaticPRM::Vertex QuasiStaticPRM::addVertex(ob::State* state,
                                                 std::vector<std::pair<Vertex, Vertex>>& edges) {
  const Vertex m = newVertex(state);
  for (Vertex n : connectionStrategy_(m))
    edges.emplace_back(n, m);
  nn_->add(m);
  return m;
}

void QuasiStaticPRM::connectInOrder(const std::vector<std::pair<Vertex, Vertex>>& edges,
                                    const std::function<bool()>& enough) {
  // Each candidate is tried if the filter lets it once the edges before it are in (PRM's
  // addMilestone), unless enough() says the roadmap has what it needs.
  const auto needed = [&](std::size_t i) {
    return !enough() && connectionFilter_(edges[i].first, edges[i].second);
  };
  const auto commit = [&](std::size_t i, bool accepted) {
    const auto [n, m] = edges[i];
    ++totalConnectionAttemptsProperty_[m];
    ++totalConnectionAttemptsProperty_[n];
    if (!accepted)
      return;
    ++successfulConnectionAttemptsProperty_[m];
    ++successfulConnectionAttemptsProperty_[n];
    addEdge(n, m);
  };
  if (workers_) {
    std::vector<PlanningWorkers::Edge> motions;
    for (const auto& [n, m] : edges)
      motions.push_back({stateProperty_[n], stateProperty_[m]});
    // Candidates joining the same two components: one accepted makes the others unneeded.
    const auto components = [&](std::size_t i) {
      const std::size_t a = disjointSets_.find_set(edges[i].first);
      const std::size_t b = disjointSets_.find_set(edges[i].second);
      return (std::min(a, b) << 32) | std::max(a, b);
    };
    workers_->checkInOrder(motions, needed, components, commit);
  } else {
    for (std::size_t i = 0; i < edges.size(); ++i)
      if (needed(i))
        commit(i,
               si_->checkMotion(stateProperty_[edges[i].first], stateProperty_[edges[i].second]));
  }
}

void QuasiStaticPRM::grow(unsigned milestones, const std::function<bool()>& stop,
                          const std::function<bool()>& enough) {
  if (!sampler_)
    sampler_ = si_->allocValidStateSampler();
  // Sampling does not depend on the roadmap's edges, so the round's milestones are sampled
  // first and their candidate edges then checked as one ordered loop (more of them at once for
  // the workers), with the roadmap that milestone-by-milestone insertion gives.
  std::vector<std::pair<Vertex, Vertex>> edges;
  ob::State* work = si_->allocState();
  for (unsigned added = 0; added < milestones && !stop();) {
    ++iterations_;
    bool found = false;
    for (unsigned attempt = 0;
         attempt < ompl::magic::FIND_VALID_STATE_ATTEMPTS_WITHOUT_TERMINATION_CHECK && !found;
         ++attempt)
      found = sampler_->sample(work);
    if (found) {
      addVertex(si_->cloneState(work), edges);
      ++added;
    }
  }
  si_->freeState(work);
  connectInOrder(edges, [&] { return stop() || enough(); });
}

void QuasiStaticPRM::addChains(std::vector<Chain>& chains, const std::function<bool()>& enough) {
  // Three halvings: a step's motion followed through up to seven states between, at its eighths.
  constexpr int kBridgeDepth = 3;
  std::vector<std::pair<Vertex, Vertex>> edges;
  std::vector<Vertex> chained;
  for (Chain& chain : chains) {
    const std::vector<ob::State*>& row = chain.states;
    std::vector<PlanningWorkers::Edge> motions;
    for (std::size_t i = 0; i + 1 < row.size(); ++i)
      motions.push_back({row[i], row[i + 1]});
    std::vector<char> valid(motions.size(), chain.checked ? 1 : 0);
    if (!chain.checked && workers_) {
      workers_->checkInOrder(
          motions, [](std::size_t) { return true; }, [](std::size_t i) { return i; },
          [&](std::size_t i, bool ok) { valid[i] = ok; });
    } else if (!chain.checked) {
      for (std::size_t i = 0; i < motions.size(); ++i)
        valid[i] = si_->checkMotion(motions[i].from, motions[i].to);
    }
    // The row with the states between, where they bridge a step, and which steps join.
    std::vector<ob::State*> states;
    std::vector<char> joined;
    for (std::size_t k = 0; k < row.size(); ++k) {
      states.push_back(row[k]);
      if (k + 1 == row.size())
        break;
      std::vector<ob::State*> between;
      const bool ok = valid[k] || (chain.between && bridge(chain, k, row[k], row[k + 1], 0.0, 1.0,
                                                           kBridgeDepth, between));
      for (ob::State* s : between) {
        states.push_back(s);
        joined.push_back(1);
      }
      joined.push_back(ok);
    }
    Vertex previous = 0;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const bool starts = k == 0 || !joined[k - 1];
      const bool ends = k + 1 == states.size() || !joined[k];
      // A chain that starts where an earlier one ends (a passage's end and the end shape
      // relaxed from it) shares its milestone: the chains' ends are no neighbours of each
      // other's within one call (they join the nearest-neighbour structure after it).
      // Exactly the same coordinates, not equal to OMPL's tolerance: the motion records are
      // keyed by the exact coordinates (an edge kept between states a round-off apart would
      // have no record to replay).
      const auto same = std::find_if(chained.begin(), chained.end(), [&](Vertex u) {
        return (starts || ends) && sameCoordinates(stateProperty_[u], states[k]);
      });
      Vertex v;
      if (same != chained.end()) {
        si_->freeState(states[k]);
        v = *same;
      } else {
        v = newVertex(states[k]);
        if (starts || ends)
          for (Vertex n : connectionStrategy_(v))
            edges.emplace_back(n, v);
        // Only a chain's ends become neighbours of later milestones: its states lie a small
        // motion apart, so a milestone near a chain would spend all its K attempts on one
        // chain, and the ends reach it anyway (joggle_wall: 2 388 milestones and 10.6 s with
        // every chain state a neighbour, against 1 465 and 7.5 s without passages).
        if (starts || ends)
          chained.push_back(v);
      }
      if (!starts)
        addEdge(previous, v);
      previous = v;
    }
  }
  for (Vertex v : chained)
    nn_->add(v);
  connectInOrder(edges, enough);
}

bool QuasiStaticPRM::sameCoordinates(const ob::State* a, const ob::State* b) const {
  std::vector<double> x, y;
  si_->getStateSpace()->copyToReals(x, a);
  si_->getStateSpace()->copyToReals(y, b);
  return x == y;
}

bool QuasiStaticPRM::bridge(const Chain& chain, std::size_t k, const ob::State* from,
                            const ob::State* to, double f0, double f1, int depth,
                            std::vector<ob::State*>& out) {
  if (depth == 0)
    return false;
  const double fm = 0.5 * (f0 + f1);
  ob::State* mid = chain.between(k, fm);
  if (!mid)
    return false;
  std::vector<ob::State*> left, right;
  const bool ok =
      (si_->checkMotion(from, mid) || bridge(chain, k, from, mid, f0, fm, depth - 1, left)) &&
      (si_->checkMotion(mid, to) || bridge(chain, k, mid, to, fm, f1, depth - 1, right));
  if (!ok) {
    si_->freeState(mid);
    for (ob::State* s : left)
      si_->freeState(s);
    for (ob::State* s : right)
      si_->freeState(s);
    return false;
  }
  out.insert(out.end(), left.begin(), left.end());
  out.push_back(mid);
  out.insert(out.end(), right.begin(), right.end());
  return true;
}

namespace {

/// OMPL's random bounce motion (SpaceInformation::randomBounceMotion) from `from` through the
/// given samples, with a chosen validator: each sample is moved towards from the last state
/// reached, and kept (as far as the motion got) when the motion made any progress. Returns how
/// many of `states` (the samples, overwritten where cut short) were kept.
unsigned bounce(const ob::SpaceInformation& si, const ob::MotionValidator& validator,
                const ob::State* from, const std::vector<ob::State*>& states) {
  const ob::State* prev = from;
  unsigned kept = 0;
  for (ob::State* sample : states) {
    ob::State* target = states[kept];
    if (target != sample)
      si.copyState(target, sample);
    std::pair<ob::State*, double> last_valid{target, 0.0};
    if (validator.checkMotion(prev, target, last_valid) ||
        last_valid.second > std::numeric_limits<double>::epsilon())
      prev = states[kept++];
  }
  return kept;
}

}  // namespace

void QuasiStaticPRM::enhance(unsigned nodes, const std::function<bool()>& stop,
                             const std::function<bool()>& enough) {
  if (!simpleSampler_)
    simpleSampler_ = si_->allocStateSampler();
  // Bounce from milestones in proportion to their failed connection attempts (Kavraki et al.).
  ompl::PDF<Vertex> pdf;
  for (auto [it, end] = boost::vertices(g_); it != end; ++it) {
    const double total = static_cast<double>(totalConnectionAttemptsProperty_[*it]);
    pdf.add(*it, (total - static_cast<double>(successfulConnectionAttemptsProperty_[*it])) / total);
  }
  if (pdf.empty())
    return;
  // Where a bounce starts and the states it bounces towards do not depend on other bounces, so
  // a batch is drawn first, its motions run on the workers, and its milestones are then added
  // in order: the roadmap is the one of bounces run one after the other.
  for (unsigned added = 0; added < nodes && !stop() && !enough();) {
    std::vector<Bounce> batch(nodes - added);
    for (Bounce& b : batch) {
      ++iterations_;
      b.from = pdf.sample(rng_.uniform01());
      b.states.resize(kBounceSteps);
      si_->allocStates(b.states);
      for (ob::State* s : b.states) {
        simpleSampler_->sampleUniform(s);
        if (keep_shape_)
          keep_shape_(stateProperty_[b.from], s);
      }
    }
    runBounces(batch);
    added += addBounces(batch, stop, enough);
  }
}

void QuasiStaticPRM::extendComponent(Vertex a, unsigned nodes, const std::function<bool()>& stop,
                                     const std::function<bool()>& enough) {
  if (!simpleSampler_)
    simpleSampler_ = si_->allocStateSampler();
  // The extensions of one batch start from the component as it was before the batch, so they
  // can run on the workers; each batch is one milestone per try, added in order.
  for (unsigned added = 0, tries = 0; added < nodes && tries < 4 * nodes && !stop() && !enough();) {
    std::vector<Bounce> batch(nodes - added);
    for (Bounce& b : batch) {
      ++iterations_;
      b.states.resize(1);
      si_->allocStates(b.states);
      simpleSampler_->sampleUniform(b.states[0]);
      b.from = nearestInComponent(a, b.states[0]);
      if (keep_shape_)
        keep_shape_(stateProperty_[b.from], b.states[0]);
    }
    tries += static_cast<unsigned>(batch.size());
    runBounces(batch);
    added += addBounces(batch, stop, enough);
  }
}

unsigned QuasiStaticPRM::addBounces(std::vector<Bounce>& batch, const std::function<bool()>& stop,
                                    const std::function<bool()>& enough) {
  unsigned added = 0;
  for (Bounce& b : batch) {
    if (b.kept > 0 && !stop() && !enough()) {
      for (unsigned i = 0; i < b.records.size(); ++i)
        workers_->keep(i == 0 ? stateProperty_[b.from] : b.states[i - 1], b.states[i],
                       std::move(b.records[i]));
      const Vertex last = insertMilestone(si_->cloneState(b.states[b.kept - 1]));
      addBounceChain(b.from, last, b.states, b.kept - 1);
      ++added;
    }
    si_->freeStates(b.states);
  }
  return added;
}

void QuasiStaticPRM::runBounces(std::vector<Bounce>& batch) {
  if (!workers_) {
    for (Bounce& b : batch)
      b.kept = bounce(*si_, *si_->getMotionValidator(), stateProperty_[b.from], b.states);
    return;
  }
  // On a worker, the accepted motions' records are taken from what its validator kept at once (it
  // goes on to other work) and handed to the planner's when the bounce's milestone is added.
  workers_->forEachMotion(
      batch.size(), [&](ContinuationMotionValidator& v, MotionRecords& kept, std::size_t i) {
        Bounce& b = batch[i];
        b.kept = bounce(*si_, v, stateProperty_[b.from], b.states);
        for (unsigned k = 0; k < b.kept; ++k)
          b.records.push_back(kept.take(
              workers_->key(k == 0 ? stateProperty_[b.from] : b.states[k - 1], b.states[k])));
      });
}

QuasiStaticPRM::Vertex QuasiStaticPRM::newVertex(ob::State* state) {
  const Vertex m = boost::add_vertex(g_);
  stateProperty_[m] = state;
  totalConnectionAttemptsProperty_[m] = 1;
  successfulConnectionAttemptsProperty_[m] = 0;
  disjointSets_.make_set(m);
  return m;
}

void QuasiStaticPRM::addEdge(Vertex a, Vertex b) {
  boost::add_edge(
      a, b, Graph::edge_property_type(opt_->motionCost(stateProperty_[a], stateProperty_[b])), g_);
  uniteComponents(a, b);
}

void QuasiStaticPRM::addBounceChain(Vertex v, Vertex last, const std::vector<ob::State*>& states,
                                    unsigned count) {
  for (unsigned i = 0; i < count; ++i) {
    const Vertex m = newVertex(si_->cloneState(states[i]));
    addEdge(v, m);
    nn_->add(m);
    v = m;
  }
  if (count > 0 || !sameComponent(v, last))
    addEdge(v, last);
}

std::vector<ob::State*> QuasiStaticPRM::path(Vertex a, Vertex b) {
  const ob::PathPtr p = constructSolution(a, b);
  auto& geometric = static_cast<ompl::geometric::PathGeometric&>(*p);
  std::vector<ob::State*> out;
  for (ob::State* s : geometric.getStates())
    out.push_back(si_->cloneState(s));
  return out;
}

unsigned long QuasiStaticPRM::components() {
  std::set<Vertex> roots;
  for (auto [it, end] = boost::vertices(g_); it != end; ++it)
    roots.insert(disjointSets_.find_set(*it));
  return roots.size();
}

unsigned long QuasiStaticPRM::componentSize(Vertex a) {
  unsigned long n = 0;
  const Vertex root = disjointSets_.find_set(a);
  for (auto [it, end] = boost::vertices(g_); it != end; ++it)
    n += disjointSets_.find_set(*it) == root;
  return n;
}

QuasiStaticPRM::Vertex QuasiStaticPRM::nearestInComponent(Vertex a, const ob::State* state) {
  Vertex best = a;
  double best_d = std::numeric_limits<double>::infinity();
  const Vertex root = disjointSets_.find_set(a);
  for (auto [it, end] = boost::vertices(g_); it != end; ++it) {
    if (disjointSets_.find_set(*it) != root)
      continue;
    const double d = si_->distance(stateProperty_[*it], state);
    if (d < best_d) {
      best_d = d;
      best = *it;
    }
  }
  return best;
}

double QuasiStaticPRM::closestInComponent(Vertex a, const ob::State* b) {
  double best = std::numeric_limits<double>::infinity();
  const Vertex root = disjointSets_.find_set(a);
  for (auto [it, end] = boost::vertices(g_); it != end; ++it) {
    if (disjointSets_.find_set(*it) == root)
      best = std::min(best, si_->distance(stateProperty_[*it], b));
  }
  return best;
}

}  // namespace defvol
