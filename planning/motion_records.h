#pragma once
// The motion checks a plan kept: the accepted motions, so that its path can be recomputed
// exactly (each motion's record by the keys of its end states, ConfigurationSpace::key), and the
// count of the checks as edges tried, valid and rejected. The motion validator's check returns
// what it found and the records it made (continuation_motion_validator.h); the plan (and each
// worker thread) keeps them here, apart from the validator, which holds no state of its own.
#include <map>
#include <utility>
#include <vector>

#include "planning/configuration.h"
#include "planning/planning_stats.h"
#include "solve/verdict.h"

namespace defvol {

/// What is kept of an accepted motion: enough to recompute it.
struct MotionRecord {
  Configuration to;           ///< the configuration planned towards (beyond the end when cut short)
  std::vector<double> steps;  ///< accepted interpolation parameters
  double length = 0.0;        ///< state-space distance actually travelled
  double max_energy = 0.0;
};

/// The keys of a motion's two end states, from and to.
using MotionKey = std::pair<std::vector<double>, std::vector<double>>;

/// What checking one motion found, and the records of what it accepted: the motion, or the
/// stretch up to the last valid state OMPL asked for.
struct MotionCheck {
  MotionKey key;  ///< the motion's, from and to
  bool valid = false;
  Fault fault = Fault::kNone;  ///< why not valid
  long steps = 0;              ///< continuation steps accepted along it
  /// The verdict holds whenever the motion is checked again: it ended on a node, whose shape no
  /// later motion replaces (a motion towards any other state may be answered otherwise once the
  /// state is a node, its end shape given).
  bool repeatable = false;
  std::vector<std::pair<MotionKey, MotionRecord>> records;
};

/// A rejection that holds whenever the motion is checked again: a repeatable check's, for any
/// fault but running out of time.
inline bool definite(const MotionCheck& c) {
  return c.repeatable && !c.valid && c.fault != Fault::kStopped;
}

class MotionRecords {
 public:
  /// Counts c among the edges and keeps its records, and its verdict when it is a definite
  /// rejection; returns c.valid. The edge counts are of the checks kept, so that a plan's counts
  /// do not depend on its threads.
  bool keep(MotionCheck c);
  /// The definite rejection kept for the motion `key`, or nullptr: a check's verdict depends on
  /// its two states alone, so the motion need not be checked again.
  const Fault* rejection(const MotionKey& key) const {
    const auto it = rejected_.find(key);
    return it == rejected_.end() ? nullptr : &it->second;
  }
  /// Counts a motion answered from its kept rejection instead of a check.
  void keepCached() { ++edges_.cached; }
  /// The checks kept, as edges.
  const EdgeCounts& edges() const { return edges_; }
  /// Keeps r as the record of the motion `key` (replacing one kept before).
  void add(MotionKey key, MotionRecord r) { records_[std::move(key)] = std::move(r); }
  /// The record of the motion from a to b as accepted (forward), or nullptr.
  const MotionRecord* find(const std::vector<double>& a, const std::vector<double>& b) const {
    const auto it = records_.find({a, b});
    return it == records_.end() ? nullptr : &it->second;
  }
  /// The record of the accepted motion `key`, removed from here (a worker's records, handed to
  /// the plan's).
  MotionRecord take(const MotionKey& key);

 private:
  std::map<MotionKey, MotionRecord> records_;
  std::map<MotionKey, Fault> rejected_;  ///< definite rejections
  EdgeCounts edges_;
};

}  // namespace defvol
