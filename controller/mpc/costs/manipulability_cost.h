#pragma once
// Manipulability, STORM's form: m = sqrt(det(J J^T)) (Yoshikawa's measure, the 6x6 form; the paper's
// |J^T J| is singular for a 7-DoF arm), cost weight * max(0, threshold - m) / threshold.
#include "controller/common/config_fields.h"
#include "controller/mpc/cost_term.h"

namespace handover {

struct ManipulabilityCostConfig {
  double weight = 30.0;
  double threshold = 0.03;
};
inline void fields(ConfigFields& f, ManipulabilityCostConfig& c) {
  f.field("weight", c.weight, 0, 1e9);
  f.field("threshold", c.threshold, 1e-6, 1);
}

class ManipulabilityCost final : public CostTermT<ManipulabilityCost> {
 public:
  explicit ManipulabilityCost(const ManipulabilityCostConfig& c) : CostTermT("manipulability"), c_(c) {}

  template <typename V, typename S>
  void eval(const StepKinematics<V>& k, const PreparedGoals<S>&, V& cost) const {
    cost = cost + simd::vmax(static_cast<S>(c_.threshold) - manipulability<V, S>(k.J), V{}) *
                      static_cast<S>(c_.weight / c_.threshold);
  }

  // det(J J^T) by Bareiss' fraction-free elimination on the lower triangle: step k replaces each entry
  // (r, c > k) by (p_k a_rc - a_rk a_ck) / p_(k-1), p_k the pivot; the last entry is the determinant. Each
  // division is by the previous step's pivot, so it runs beside the next step instead of in front of it
  // (LDL^T divides by the current pivot: five divisions in a row on the critical path). A divisor is
  // clamped above zero. Then the square root.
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
    V inv_prev = V{} + S(1);
#pragma GCC unroll 5
    for (int k = 0; k < 5; ++k) {
      const V p = A[k][k];
#pragma GCC unroll 6
      for (int r = k + 1; r < 6; ++r)
#pragma GCC unroll 6
        for (int c = k + 1; c <= r; ++c) {
          const V v = p * A[r][c] - A[r][k] * A[c][k];
          A[r][c] = k == 0 ? v : v * inv_prev;
        }
      inv_prev = S(1) / simd::vmax(p, V{} + S(1e-20));
    }
    const V det = A[5][5];
    return simd::vsqrt(simd::vmax(det, V{}));
  }

 private:
  ManipulabilityCostConfig c_;
};

}  // namespace handover
