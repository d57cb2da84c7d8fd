#pragma once
// How well a model's scores order what a reference orders: Spearman's rank correlation (ties share their
// mean rank), and top-1 agreement within groups (a scenario's grasp set: does the model's best grasp
// score, by the reference, within `tolerance` of the reference's best?).
#include <string>
#include <vector>

namespace handover {

double spearman(const std::vector<double>& a, const std::vector<double>& b);

struct TopOneAgreement {
  int groups = 0, agreed = 0;
  double rate() const { return groups ? double(agreed) / groups : 0; }
};
TopOneAgreement topOneAgreement(const std::vector<std::string>& group, const std::vector<double>& model,
                                const std::vector<double>& reference, double tolerance = 0);

}  // namespace handover
