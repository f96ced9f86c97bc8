#include "body/fem_energy.h"

#include <Eigen/Eigenvalues>
#include <cassert>
#include <cmath>
#include <limits>

#include "body/hyperelastic_law.h"
#include "core/wide_simd.h"

namespace defvol {

using Eigen::Matrix3d;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// F = Σ_a x_a ∇N_aᵀ over the element's nodes, ∇N_a at g[3a..3a+2].
Matrix3d deformationGradient(const Points& X, const int* nodes, int node_count, const double* g) {
  Matrix3d F = Matrix3d::Zero();
  for (int a = 0; a < node_count; ++a) {
    const double* ga = g + 3 * a;
    const auto x = X.row(nodes[a]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        F(i, j) += x(i) * ga[j];
  }
  return F;
}

constexpr int kMaxNodes = 64;  // (3 + 1)³: cubic along every axis

// Node loops run to the node count rounded up to a multiple of 4 (the padding zero): whole AVX2
// vectors, no remainder loops (measured: a third off the kernels' time at 27 nodes).
int padded(int n) {
  return (n + 3) & ~3;
}

// The gradients of one quadrature point, axis by axis: g[d][a] = ∂N_a/∂X_d, zero past the nodes.
struct PointGradients {
  double g[3][kMaxNodes];
  PointGradients(const double* aos, int n) {
    for (int d = 0; d < 3; ++d)
      for (int a = n; a < padded(n); ++a)
        g[d][a] = 0.0;
    for (int a = 0; a < n; ++a)
      for (int d = 0; d < 3; ++d)
        g[d][a] = aos[3 * a + d];
  }
};

// v[d][a] = (M ∇N_a)_d for every node: F∇N_a, F⁻ᵀ∇N_a (zero in the padding).
void mapGradients(const Matrix3d& M, const PointGradients& p, int n, double v[3][kMaxNodes]) {
  for (int d = 0; d < 3; ++d)
    for (int a = 0; a < padded(n); ++a)
      v[d][a] = M(d, 0) * p.g[0][a] + M(d, 1) * p.g[1][a] + M(d, 2) * p.g[2][a];
}

// One quadrature point's rank-one parts, α v_a,i v_b,k + β v_b,i v_a,k in K_(a,i),(b,k) (α
// λ-like, β μ-like): every law here has them, v its mapped gradients (F⁻ᵀ∇N or F∇N).
struct OuterTerms {
  double v[3][kMaxNodes];
  double alpha, beta;
};

// Adds every point's outer terms to the blocks i ≤ k. Each column is summed over the points and
// written once: a point at a time, the element matrix (54 KB at 27 nodes) went through the cache
// 18 times and the stores bounded the kernel (measured). LD, the padded node count, is a constant
// where it is known, so that a column's sum stays in registers. Two multiply-adds per entry and
// point, a contiguous.
template <int LD>
DEFVOL_INLINE void outerTermsBody(const std::vector<OuterTerms>& points, int n, int ld,
                                  FemElementMatrix& K) {
  const int width = LD > 0 ? LD : ld;
  double sum[kMaxNodes];
  for (int i = 0; i < 3; ++i)
    for (int k = i; k < 3; ++k)
      for (int b = 0; b < n; ++b) {
        for (int a = 0; a < width; ++a)
          sum[a] = 0.0;
        for (const OuterTerms& p : points) {
          const double sk = p.alpha * p.v[k][b], si = p.beta * p.v[i][b];
          for (int a = 0; a < width; ++a)
            sum[a] += p.v[i][a] * sk + p.v[k][a] * si;
        }
        double* col = K.v.data() + ((3 * i + k) * n + b) * width;
        for (int a = 0; a < width; ++a)
          col[a] += sum[a];
      }
}

DEFVOL_WIDE_SIMD void addOuterTerms28(const std::vector<OuterTerms>& points, int n,
                                      FemElementMatrix& K) {
  outerTermsBody<28>(points, n, K.ld, K);
}
DEFVOL_WIDE_SIMD void addOuterTerms36(const std::vector<OuterTerms>& points, int n,
                                      FemElementMatrix& K) {
  outerTermsBody<36>(points, n, K.ld, K);
}
DEFVOL_WIDE_SIMD void addOuterTermsAny(const std::vector<OuterTerms>& points, int n,
                                       FemElementMatrix& K) {
  outerTermsBody<0>(points, n, K.ld, K);
}

void addOuterTerms(const std::vector<OuterTerms>& points, int n, FemElementMatrix& K) {
  switch (K.ld) {
    case 28:  // 27 nodes: quadratic blocks
      return addOuterTerms28(points, n, K);
    case 36:  // 36: cubic along the pipe
      return addOuterTerms36(points, n, K);
    default:
      return addOuterTermsAny(points, n, K);
  }
}

// K_ab += (∇N_a·∇N_b) B + (∇N_aᵀ S ∇N_b) I for every node pair, into the blocks i ≤ k: the laws'
// terms that pair two gradients through a 3×3 matrix.
DEFVOL_WIDE_SIMD void addGradientPairTerms(const PointGradients& p, int n, const Matrix3d& B,
                                           const Matrix3d& S, FemElementMatrix& K) {
  const int ld = K.ld;
  double sg[3][kMaxNodes];
  mapGradients(S, p, n, sg);
  for (int b = 0; b < n; ++b) {
    double d[kMaxNodes], s[kMaxNodes];
    for (int a = 0; a < ld; ++a) {
      d[a] = p.g[0][a] * p.g[0][b] + p.g[1][a] * p.g[1][b] + p.g[2][a] * p.g[2][b];
      s[a] = p.g[0][a] * sg[0][b] + p.g[1][a] * sg[1][b] + p.g[2][a] * sg[2][b];
    }
    for (int i = 0; i < 3; ++i)
      for (int k = i; k < 3; ++k) {
        double* col = K.v.data() + ((3 * i + k) * n + b) * ld;
        const double bik = B(i, k);
        if (i == k) {
          for (int a = 0; a < ld; ++a)
            col[a] += bik * d[a] + s[a];
        } else {
          for (int a = 0; a < ld; ++a)
            col[a] += bik * d[a];
        }
      }
  }
}

// Neo-Hookean. The tangent's quadratic form in dF, with M = F⁻¹dF and c = μ − λ ln J, is
// μ‖dF‖² + λ (tr M)² + c tr(M²); with h = F⁻ᵀ∇N the exact blocks are
// K_ab = w[μ (∇N_a·∇N_b) I + λ h_a h_bᵀ + c h_b h_aᵀ], the first μ times the type's gram, added
// once per element. tr(M²) = ‖sym M‖² − ‖skew M‖², and only the part against c's sign can be
// negative; since ‖M‖ ≤ ‖dF‖/σ_min (σ_min F's smallest singular value), μ‖dF‖² covers up to
// μσ²_min of it. The semidefinite model (psd) keeps that much and drops the rest:
// c_s‖sym M‖² − c_k‖skew M‖² = ((c_s − c_k)/2)‖M‖² + ((c_s + c_k)/2) tr(M²), whose ‖M‖² part pairs
// gradients through F⁻ᵀF⁻¹. Exact wherever the exact form is positive (near rest), and a
// closed form: measured, the same Newton iterations as projecting each point's 9×9 tangent on its
// eigenvalues, at a fraction of the cost.
void addNeoHookeanPoint(const Material& m, const Matrix3d& F, const PointGradients& p, int n,
                        double w, bool psd, OuterTerms& outer, FemElementMatrix& K) {
  const Matrix3d G = F.inverse().transpose();
  const double c = m.mu - m.lambda * std::log(F.determinant());
  double c_sym = c, c_skew = c;
  if (psd) {
    Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
    eig.computeDirect(F.transpose() * F, Eigen::EigenvaluesOnly);
    const double cover = m.mu * std::max(eig.eigenvalues()(0), 0.0);
    (c >= 0.0 ? c_skew : c_sym) = c >= 0.0 ? std::min(c, cover) : std::max(c, -cover);
  }
  mapGradients(G, p, n, outer.v);
  outer.alpha = w * m.lambda;
  outer.beta = 0.5 * w * (c_sym + c_skew);
  if (c_sym != c_skew)
    addGradientPairTerms(p, n, (0.5 * w * (c_sym - c_skew)) * G * G.transpose(), Matrix3d::Zero(),
                         K);
}

// St. Venant–Kirchhoff: K_ab = w[(∇N_aᵀ S ∇N_b) I + μ (∇N_a·∇N_b) F Fᵀ + λ f_a f_bᵀ + μ f_b f_aᵀ],
// f = F∇N, S the second Piola–Kirchhoff stress. All but the S term (the material part,
// 2μ‖sym(FᵀdF)‖² + λ (tr FᵀdF)²) are semidefinite; the model (psd) clamps S's negative
// principal stresses to zero.
void addStVenantKirchhoffPoint(const Material& m, const Matrix3d& F, const PointGradients& p, int n,
                               double w, bool psd, OuterTerms& outer, FemElementMatrix& K) {
  const Matrix3d E = 0.5 * (F.transpose() * F - Matrix3d::Identity());
  Matrix3d S = m.lambda * E.trace() * Matrix3d::Identity() + 2.0 * m.mu * E;
  if (psd) {
    Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
    eig.computeDirect(S);
    S = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() *
        eig.eigenvectors().transpose();
  }
  mapGradients(F, p, n, outer.v);
  outer.alpha = w * m.lambda;
  outer.beta = w * m.mu;
  addGradientPairTerms(p, n, w * m.mu * F * F.transpose(), w * S, K);
}

}  // namespace

double femEnergy(const FemMesh& mesh, FemLaw law, const Material& material, const Points& X) {
  double e = 0.0;
  for (int el = 0; el < mesh.elementCount(); ++el) {
    const FemElementType& t = mesh.typeOf(el);
    const int* nodes = mesh.nodesOf(el);
    for (int q = 0; q < t.point_count; ++q) {
      const Matrix3d F = deformationGradient(X, nodes, t.node_count, t.gradAt(q));
      const double psi = energyDensity(law, material, F);
      if (!std::isfinite(psi))
        return kInf;
      e += t.weight[q] * psi;
    }
  }
  return e;
}

double femAddEnergyAndGradient(const FemMesh& mesh, FemLaw law, const Material& material,
                               const Points& X, Points& G) {
  double e = 0.0;
  Matrix3d P;
  for (int el = 0; el < mesh.elementCount(); ++el) {
    const FemElementType& t = mesh.typeOf(el);
    const int* nodes = mesh.nodesOf(el);
    for (int q = 0; q < t.point_count; ++q) {
      const double* g = t.gradAt(q);
      const Matrix3d F = deformationGradient(X, nodes, t.node_count, g);
      const double psi = energyDensity(law, material, F, &P);
      if (!std::isfinite(psi))
        return kInf;
      const double w = t.weight[q];
      e += w * psi;
      const Matrix3d wP = w * P;
      for (int a = 0; a < t.node_count; ++a) {  // ∂E/∂x_a = w P ∇N_a
        const double* ga = g + 3 * a;
        auto row = G.row(nodes[a]);
        for (int i = 0; i < 3; ++i)
          row(i) += wP(i, 0) * ga[0] + wP(i, 1) * ga[1] + wP(i, 2) * ga[2];
      }
    }
  }
  return e;
}

void femElementHessian(const FemMesh& mesh, FemLaw law, const Material& material, int element,
                       const Points& X, HessianModel model, FemElementMatrix& K) {
  const FemElementType& t = mesh.typeOf(element);
  const int* nodes = mesh.nodesOf(element);
  const int n = t.node_count;
  assert(n <= kMaxNodes);
  K.n = n;
  K.ld = padded(n);
  K.v.assign(9 * n * K.ld, 0.0);
  const bool psd = model != HessianModel::kExact;
  std::vector<OuterTerms> outer(t.point_count);
  for (int q = 0; q < t.point_count; ++q) {
    const PointGradients p(t.gradAt(q), n);
    const Matrix3d F = deformationGradient(X, nodes, n, t.gradAt(q));
    if (law == FemLaw::kNeoHookean)
      addNeoHookeanPoint(material, F, p, n, t.weight[q], psd, outer[q], K);
    else
      addStVenantKirchhoffPoint(material, F, p, n, t.weight[q], psd, outer[q], K);
  }
  addOuterTerms(outer, n, K);
  const int ld = K.ld;
  if (law == FemLaw::kNeoHookean) {
    for (int i = 0; i < 3; ++i)
      for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a)
          K.v[((3 * i + i) * n + b) * ld + a] += material.mu * t.gram[b * n + a];
  }
  // The blocks k < i are the transposes of the blocks i < k.
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < i; ++k)
      for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a)
          K.v[((3 * i + k) * n + b) * ld + a] = K.v[((3 * k + i) * n + a) * ld + b];
}

Eigen::VectorXd femMassStrain(const FemMesh& mesh, const Points& X) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(X.rows());
  for (int el = 0; el < mesh.elementCount(); ++el) {
    const FemElementType& t = mesh.typeOf(el);
    const int* nodes = mesh.nodesOf(el);
    for (int b = 0; b < t.node_count; ++b) {
      const Matrix3d F = deformationGradient(X, nodes, t.node_count, t.nodeGradAt(b));
      const Matrix3d E = 0.5 * (F.transpose() * F - Matrix3d::Identity());
      double& m = out(nodes[b]);
      if (!E.allFinite()) {  // a non-finite shape must fail every strain limit
        m = kInf;
        continue;
      }
      Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
      eig.computeDirect(E, Eigen::EigenvaluesOnly);  // closed form, ascending
      const Eigen::Vector3d principal = eig.eigenvalues();
      const double s =
          std::abs(principal(0)) > std::abs(principal(2)) ? principal(0) : principal(2);
      if (std::abs(s) > std::abs(m))
        m = s;
    }
  }
  return out;
}

}  // namespace defvol
