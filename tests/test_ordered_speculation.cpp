// The ordered speculation runner against the loop it stands for: PRM's edge loop, simulated
// with a union-find over random candidate lists and random check results. The commits (which
// candidates, what result, in what order) must be those of the sequential loop for any number
// of workers, however the checks' durations interleave.
#include <gtest/gtest.h>

#include <chrono>
#include <numeric>
#include <random>
#include <stdexcept>
#include <thread>

#include "planning/ordered_speculation.h"

namespace defvol {
namespace {

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t a) { return parent[a] == a ? a : parent[a] = find(parent[a]); }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

/// A round of milestones m, each with candidate neighbours: the checks' outcomes are fixed by
/// the (candidate, milestone) pair, as a motion's validity is by its two states.
struct Round {
  std::size_t vertices = 0;
  std::vector<std::pair<std::size_t, std::size_t>> edges;  // (candidate, milestone)
  std::vector<bool> valid;
  std::vector<int> micros;  // how long each check takes
};

Round randomRound(std::mt19937& rng) {
  Round r;
  r.vertices = 4 + rng() % 40;
  for (std::size_t m = 1; m < r.vertices; ++m)
    for (int k = 0, n = 1 + static_cast<int>(rng() % 8); k < n; ++k) {
      r.edges.emplace_back(rng() % m, m);
      r.valid.push_back(rng() % 3 == 0);
      r.micros.push_back(static_cast<int>(rng() % 300));
    }
  return r;
}

using Commits = std::vector<std::pair<std::size_t, bool>>;

Commits sequential(const Round& r) {
  UnionFind uf(r.vertices);
  Commits out;
  for (std::size_t i = 0; i < r.edges.size(); ++i) {
    const auto [n, m] = r.edges[i];
    if (uf.find(n) == uf.find(m))
      continue;
    out.emplace_back(i, r.valid[i]);
    if (r.valid[i])
      uf.unite(n, m);
  }
  return out;
}

/// pair_groups: candidates joining the same two components form a group (the runner's
/// contract); otherwise only the candidate's own end (a group that breaks it: slower, never
/// wrong).
Commits speculative(const Round& r, OrderedSpeculation& runner, bool pair_groups = true) {
  UnionFind uf(r.vertices);
  Commits out;
  OrderedSpeculation::Loop loop;
  loop.n = r.edges.size();
  loop.needed = [&](std::size_t i) {
    return uf.find(r.edges[i].first) != uf.find(r.edges[i].second);
  };
  loop.group = [&](std::size_t i) {
    const std::size_t a = uf.find(r.edges[i].first), b = uf.find(r.edges[i].second);
    return pair_groups ? std::min(a, b) * r.vertices + std::max(a, b) : a;
  };
  loop.check = [&](int, std::size_t i, const std::atomic<bool>& cancel) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(r.micros[i]);
    while (std::chrono::steady_clock::now() < until)
      if (cancel.load())
        return false;  // a cancelled check's answer must never be committed
    return static_cast<bool>(r.valid[i]);
  };
  loop.commit = [&](std::size_t i, bool ok) {
    out.emplace_back(i, ok);
    if (ok)
      uf.unite(r.edges[i].first, r.edges[i].second);
  };
  runner.run(loop);
  return out;
}

TEST(OrderedSpeculationThreads, CommitsWhatTheSequentialLoopWouldForAnyWorkerCount) {
  std::mt19937 rng(7);
  for (int workers : {1, 2, 4}) {
    OrderedSpeculation runner(workers);
    for (int round = 0; round < 40; ++round) {
      const Round r = randomRound(rng);
      EXPECT_EQ(speculative(r, runner), sequential(r)) << workers << " workers, round " << round;
    }
    // With several workers something ran ahead; with one, nothing is ever dropped.
    if (workers == 1)
      EXPECT_EQ(runner.counts().discarded, 0);
    else
      EXPECT_GT(runner.counts().checks, 0);
  }
}

TEST(OrderedSpeculationThreads, AGroupingThatBreaksTheContractCostsTimeNotCorrectness) {
  std::mt19937 rng(11);
  OrderedSpeculation runner(2);
  for (int round = 0; round < 20; ++round) {
    const Round r = randomRound(rng);
    EXPECT_EQ(speculative(r, runner, false), sequential(r)) << "round " << round;
  }
}

TEST(OrderedSpeculationThreads, RunsIndependentItemsOnEveryWorker) {
  OrderedSpeculation runner(2);
  std::vector<std::thread::id> ran_on(64);
  OrderedSpeculation::Loop loop;
  loop.n = ran_on.size();
  loop.needed = [](std::size_t) { return true; };
  loop.check = [&](int, std::size_t i, const std::atomic<bool>&) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    ran_on[i] = std::this_thread::get_id();
    return true;
  };
  std::size_t committed = 0;
  loop.commit = [&](std::size_t i, bool) { EXPECT_EQ(i, committed++); };
  runner.run(loop);
  EXPECT_EQ(committed, ran_on.size());
  std::sort(ran_on.begin(), ran_on.end());
  EXPECT_EQ(std::unique(ran_on.begin(), ran_on.end()) - ran_on.begin(), 2)
      << "both workers took items";
  EXPECT_EQ(std::count(ran_on.begin(), ran_on.end(), std::this_thread::get_id()), 0);
}

// A check that throws on a worker thread would end the process there (std::terminate): the
// exception comes out of run() on the calling thread instead, and the runner works on after.
TEST(OrderedSpeculationThreads, ACheckThatThrowsIsRethrownOnTheCallingThread) {
  OrderedSpeculation runner(2);
  OrderedSpeculation::Loop loop;
  loop.n = 40;
  loop.needed = [](std::size_t) { return true; };
  loop.check = [](int, std::size_t i, const std::atomic<bool>&) {
    if (i == 17)
      throw std::runtime_error("check 17 failed");
    return true;
  };
  std::size_t committed = 0;
  loop.commit = [&](std::size_t, bool) { ++committed; };
  try {
    runner.run(loop);
    ADD_FAILURE() << "run() returned";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "check 17 failed");
  }
  EXPECT_LE(committed, 17u) << "nothing commits past the check that threw";
  loop.check = [](int, std::size_t, const std::atomic<bool>&) { return true; };
  committed = 0;
  runner.run(loop);
  EXPECT_EQ(committed, 40u);
}

TEST(OrderedSpeculationThreads, AnEmptyLoopCommitsNothing) {
  OrderedSpeculation runner(2);
  OrderedSpeculation::Loop loop;
  loop.commit = [](std::size_t, bool) { ADD_FAILURE(); };
  runner.run(loop);
  EXPECT_EQ(runner.counts().checks, 0);
}

}  // namespace
}  // namespace defvol
