#pragma once
// One term of the MPC's cost: it adds its weighted cost for one rollout step of a block of particles.
// Terms are const and hold only their parameters; the MPC core calls them without knowing which they are.
#include <memory>
#include <string>

#include "controller/mpc/mpc_goals.h"
#include "controller/mpc/rollout_kinematics.h"

namespace handover {

class CostTerm {
 public:
  virtual ~CostTerm() = default;
  virtual const std::string& name() const = 0;
  // SIMD lanes (one particle each) and the double-precision scalar reference.
  virtual void add(const StepKinematics<simd::vf>& k, const PreparedGoals<float>& g, simd::vf& cost) const = 0;
  virtual void add(const StepKinematics<double>& k, const PreparedGoals<double>& g, double& cost) const = 0;
};

// Implements both add()s with one template: Derived::eval<V, S>(k, g, cost).
template <typename Derived>
class CostTermT : public CostTerm {
 public:
  explicit CostTermT(std::string name) : name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  void add(const StepKinematics<simd::vf>& k, const PreparedGoals<float>& g, simd::vf& cost) const override {
    static_cast<const Derived*>(this)->template eval<simd::vf, float>(k, g, cost);
  }
  void add(const StepKinematics<double>& k, const PreparedGoals<double>& g, double& cost) const override {
    static_cast<const Derived*>(this)->template eval<double, double>(k, g, cost);
  }

 private:
  std::string name_;
};

}  // namespace handover
