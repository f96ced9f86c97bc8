#include "body/spring_model.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "body/spring_terms.h"

namespace defvol {

using Eigen::Matrix3d;
using Eigen::Vector3d;

SpringModel::SpringModel(std::shared_ptr<const LatticeSprings> springs,
                         const SpringSettings& settings, int mass_count)
    : springs_(std::move(springs)), settings_(settings), mass_count_(mass_count) {}

double SpringModel::energy(const Points& X) const {
  double e = 0.0;
  for (const auto& s : springs_->straight) {
    const Vector3d d = X.row(s.q) - X.row(s.p);
    e += detail::straightTerm(d, s.rest, s.k, nullptr, nullptr, false);
  }
  const double zeta = settings_.zeta;
  const bool smooth = settings_.extra_bending == ExtraBending::kScaled;
  for (const auto& s : springs_->angular) {
    const Vector3d u = X.row(s.a) - X.row(s.p);
    const Vector3d v = X.row(s.b) - X.row(s.p);
    e += detail::angularTerm(u, v, s.k, s.k_extra, zeta, smooth, nullptr, nullptr);
  }
  return e;
}

double SpringModel::addEnergyAndGradient(const Points& X, Points& G) const {
  double e = 0.0;
  Vector3d g;
  for (const auto& s : springs_->straight) {
    const Vector3d d = X.row(s.q) - X.row(s.p);
    const double t = detail::straightTerm(d, s.rest, s.k, &g, nullptr, false);
    if (!std::isfinite(t))
      return detail::kInf;
    e += t;
    G.row(s.q) += g;
    G.row(s.p) -= g;
  }
  const double zeta = settings_.zeta;
  const bool smooth = settings_.extra_bending == ExtraBending::kScaled;
  detail::Vector6d g6;
  for (const auto& s : springs_->angular) {
    const Vector3d u = X.row(s.a) - X.row(s.p);
    const Vector3d v = X.row(s.b) - X.row(s.p);
    const double t = detail::angularTerm(u, v, s.k, s.k_extra, zeta, smooth, &g6, nullptr);
    if (!std::isfinite(t))
      return detail::kInf;
    e += t;
    G.row(s.a) += g6.head<3>();
    G.row(s.b) += g6.tail<3>();
    G.row(s.p) -= g6.head<3>() + g6.tail<3>();
  }
  return e;
}

void SpringModel::couplings(const std::function<void(int p, int q)>& couple) const {
  for (const auto& s : springs_->straight) {
    couple(s.p, s.p), couple(s.p, s.q), couple(s.q, s.p), couple(s.q, s.q);
  }
  for (const auto& s : springs_->angular) {
    const int m[3] = {s.p, s.a, s.b};
    for (int x : m)
      for (int y : m)
        couple(x, y);
  }
}

namespace {

/// The springs' blocks, each spring's slots looked up once.
class SpringHessian final : public HessianAssembly {
 public:
  SpringHessian(std::shared_ptr<const LatticeSprings> springs, const SpringSettings& settings,
                const std::function<BlockSlot(int, int)>& slot, const std::vector<bool>& fixed)
      : springs_(std::move(springs)),
        zeta_(settings.zeta),
        smooth_(settings.extra_bending == ExtraBending::kScaled),
        fixed_(fixed) {
    for (const auto& s : springs_->straight) {
      straight_slots_.push_back(slot(s.p, s.p));
      straight_slots_.push_back(slot(s.p, s.q));
      straight_slots_.push_back(slot(s.q, s.p));
      straight_slots_.push_back(slot(s.q, s.q));
    }
    for (const auto& s : springs_->angular) {
      const int m[3] = {s.p, s.a, s.b};
      for (int x : m)
        for (int y : m)
          angular_slots_.push_back(slot(x, y));
    }
  }

  void add(const Points& X, HessianModel model, double* values) const override {
    addStraight(X, model, values);
    addAngular(X, model, values);
  }

 private:
  std::shared_ptr<const LatticeSprings> springs_;
  double zeta_;
  bool smooth_;
  std::vector<bool> fixed_;
  std::vector<BlockSlot> straight_slots_;  // 4 per straight spring: (p,p) (p,q) (q,p) (q,q)
  std::vector<BlockSlot> angular_slots_;   // 9 per angular spring over (p, a, b)²

  void addStraight(const Points& X, HessianModel model, double* values) const {
    Matrix3d h;
    const auto& straight = springs_->straight;
    for (size_t i = 0; i < straight.size(); ++i) {
      const auto& s = straight[i];
      const BlockSlot* slots = &straight_slots_[4 * i];
      if (slots[0].start < 0 && slots[3].start < 0)
        continue;
      const Vector3d d = X.row(s.q) - X.row(s.p);
      detail::straightTerm(d, s.rest, s.k, nullptr, &h, model != HessianModel::kExact);
      addBlock(values, slots[0], h);
      addBlock(values, slots[1], -h);
      addBlock(values, slots[2], -h);
      addBlock(values, slots[3], h);
    }
  }

  void addAngular(const Points& X, HessianModel model, double* values) const {
    const auto& angular = springs_->angular;
    detail::Matrix6d h6;
    for (size_t i = 0; i < angular.size(); ++i) {
      const auto& s = angular[i];
      const BlockSlot* slots = &angular_slots_[9 * i];
      if (fixed_[s.p] && fixed_[s.a] && fixed_[s.b])
        continue;
      const Vector3d u = X.row(s.a) - X.row(s.p);
      const Vector3d v = X.row(s.b) - X.row(s.p);
      detail::angularTerm(u, v, s.k, s.k_extra, zeta_, smooth_, nullptr, &h6, model);
      const auto huu = h6.topLeftCorner<3, 3>();
      const auto huv = h6.topRightCorner<3, 3>();
      const auto hvu = h6.bottomLeftCorner<3, 3>();
      const auto hvv = h6.bottomRightCorner<3, 3>();
      // Masses (p, a, b) with u = x_a − x_p, v = x_b − x_p: the 9×9 Hessian is Bᵀ H6 B.
      const Matrix3d hpa = -(huu + hvu), hpb = -(huv + hvv);
      addBlock(values, slots[0], huu + huv + hvu + hvv);  // (p, p)
      addBlock(values, slots[1], hpa);                    // (p, a)
      addBlock(values, slots[2], hpb);                    // (p, b)
      addBlock(values, slots[3], hpa.transpose());        // (a, p)
      addBlock(values, slots[4], huu);                    // (a, a)
      addBlock(values, slots[5], huv);                    // (a, b)
      addBlock(values, slots[6], hpb.transpose());        // (b, p)
      addBlock(values, slots[7], hvu);                    // (b, a)
      addBlock(values, slots[8], hvv);                    // (b, b)
    }
  }
};

}  // namespace

std::unique_ptr<HessianAssembly> SpringModel::hessianAssembly(
    const std::function<BlockSlot(int p, int q)>& slot, const std::vector<bool>& fixed) const {
  return std::make_unique<SpringHessian>(springs_, settings_, slot, fixed);
}

Eigen::VectorXd SpringModel::massStrain(const Points& X) const {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(mass_count_);
  for (const StraightSpring& sp : springs_->straight) {
    const double e = ((X.row(sp.q) - X.row(sp.p)).norm() - sp.rest) / sp.rest;
    for (int m : {sp.p, sp.q}) {
      if (std::abs(e) > std::abs(s[m]))
        s[m] = e;
    }
  }
  return s;
}

double SpringModel::maxStrain(const Points& X) const {
  double m = 0.0;
  for (const auto& s : springs_->straight) {
    const double l = (X.row(s.q) - X.row(s.p)).norm();
    const double e = std::abs(l - s.rest) / s.rest;
    // std::max would drop a NaN; a shape with non-finite positions must fail every limit.
    if (!std::isfinite(e)) {
      return detail::kInf;
    }
    m = std::max(m, e);
  }
  return m;
}

std::string SpringModel::summary() const {
  LatticeSettings named;
  named.springs = settings_;
  return "springs (" + named.modelName() + ")";
}

}  // namespace defvol
