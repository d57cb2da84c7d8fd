#pragma once
// A contact detector network judged on a contact dataset (contact_dataset.h): its probability for every
// window, and the metrics beside the force threshold detector's on the same trials. Shared by
// `handover contact-eval` and the trainer.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmarks/harness/contact_dataset.h"
#include "controller/learned/temporal_conv_net.h"

namespace handover {

// In the order of data.samples; batched.
std::vector<double> contactProbabilities(const TemporalConvNet& net, const ContactDataset& data);

// Windows (all, and the armed ones: the detector running since the reset): AUROC, accuracy beside the
// all-negative rate, precision, recall, F1 at `fire_probability`; the threshold detector's counts on the
// armed windows; per-trial detection latency of both (the learned one fires at the `consecutive`-th armed
// window in a row at or above `fire_probability`, as LearnedContact does at run time; the windows of a
// trial are its evaluations one net period apart where the set keeps every one, stride 1; the trainer
// reports the network's own firing, consecutive 1, on its strided sets), none counted in the first
// `blank_s` after the reset (contact.learned_blank_s). std::invalid_argument below 1.
nlohmann::json contactEvaluation(const ContactDataset& data, const std::vector<double>& probability, double fire_probability,
                                 int consecutive = 1, double blank_s = 0);

// label,probability: one row per window.
std::string contactPredictionsCsv(const ContactDataset& data, const std::vector<double>& probability);
// trial,scenario,onset_s,contact_at_reset,learned_fired_s,threshold_fired_s,line_speed,depth,push,pull,back_out,
// off_centre,moving_start
std::string contactTrialsCsv(const ContactDataset& data, const std::vector<double>& probability, double fire_probability,
                             int consecutive = 1, double blank_s = 0);

}  // namespace handover
