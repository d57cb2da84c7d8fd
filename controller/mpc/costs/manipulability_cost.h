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

  // det(J J^T) as the product of the pivots of symmetric Gaussian elimination (LDL^T in place, lower
  // triangle; a pivot is clamped above zero only where it divides), then its square root.
  template <typename V, typename S>
  static V manipulability(const V (&J)[6][kDof]) {
    // Fully unrolled, so that A lives in registers.
    V A[6][6];
#pragma GCC unroll 6
    for (int r = 0; r < 6; ++r)
#pragma GCC unroll 6
      for (int c = 0; c <= r; ++c) {
        V acc = J[r][0] * J[c][0];
#pragma GCC unroll 7
        for (int j = 1; j < kDof; ++j) acc = acc + J[r][j] * J[c][j];
        A[r][c] = acc;
      }
    V det = A[0][0];
#pragma GCC unroll 6
    for (int i = 0; i < 5; ++i) {
      const V inv = S(1) / simd::vmax(A[i][i], V{} + S(1e-20));
#pragma GCC unroll 6
      for (int r = i + 1; r < 6; ++r) {
        const V f = A[r][i] * inv;
#pragma GCC unroll 6
        for (int c = i + 1; c <= r; ++c) A[r][c] = A[r][c] - f * A[c][i];
      }
      det = det * A[i + 1][i + 1];
    }
    return simd::vsqrt(simd::vmax(det, V{}));
  }

 private:
  ManipulabilityCostConfig c_;
};

}  // namespace handover
