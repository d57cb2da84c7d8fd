#pragma once
// Manipulability, STORM's form: m = sqrt(det(J J^T)) (Yoshikawa's measure, the 6x6 form; the paper's
// |J^T J| is singular for a 7-DoF arm), cost weight * max(0, threshold - m) / threshold.
#include "controller/mpc/cost_term.h"

namespace handover {

struct ManipulabilityCostConfig {
  double weight = 30.0;
  double threshold = 0.03;
};

class ManipulabilityCost final : public CostTermT<ManipulabilityCost> {
 public:
  explicit ManipulabilityCost(const ManipulabilityCostConfig& c) : CostTermT("manipulability"), c_(c) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>&, V& cost) const {
    cost = cost + simd::vmax(static_cast<S>(c_.threshold) - manipulability<V, S>(k.J), V{}) *
                      static_cast<S>(c_.weight / c_.threshold);
  }

  // det(J J^T) by an LDL^T factorisation (no square roots), then its square root.
  template <typename V, typename S>
  static V manipulability(const V (&J)[6][kDof]) {
    V A[6][6];
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c <= r; ++c) {
        V acc = V{};
        for (int j = 0; j < kDof; ++j) acc = acc + J[r][j] * J[c][j];
        A[r][c] = acc;
      }
    V L[6][6], D[6];
    V det = V{} + S(1);
    for (int i = 0; i < 6; ++i) {
      V d = A[i][i];
      for (int m = 0; m < i; ++m) d = d - L[i][m] * L[i][m] * D[m];
      D[i] = simd::vmax(d, V{} + S(1e-20));
      det = det * d;
      const V inv = S(1) / D[i];
      for (int r = i + 1; r < 6; ++r) {
        V v = A[r][i];
        for (int m = 0; m < i; ++m) v = v - L[r][m] * L[i][m] * D[m];
        L[r][i] = v * inv;
      }
    }
    return simd::vsqrt(simd::vmax(det, V{}));
  }

 private:
  ManipulabilityCostConfig c_;
};

}  // namespace handover
