#pragma once
// How well a contact detector does on held-out windows and trials: ranking (AUROC), the counts at its
// firing probability (accuracy beside the rate a detector that never fires would score, precision,
// recall, F1) and, per trial, the delay from the contact's onset to the first firing (firings before the
// onset are false alarms; a contact never fired on is a miss).
#include <string>
#include <vector>

namespace handover {

// Area under the ROC curve; ties count half. NaN without both classes.
double auroc(const std::vector<bool>& labels, const std::vector<double>& scores);

struct BinaryCounts {
  int tp = 0, fp = 0, tn = 0, fn = 0;
  int total() const { return tp + fp + tn + fn; }
  double accuracy() const;
  double allNegativeAccuracy() const;  // the share of negatives
  double precision() const;
  double recall() const;
  double f1() const;
};
BinaryCounts countAt(const std::vector<bool>& labels, const std::vector<double>& scores, double threshold);

// One detector's firing in a trial, in s from the reset (-1: never), and the trial's contact onset (-1: none).
struct TrialFiring {
  double onset = -1, fired = -1;
};
struct LatencySummary {
  int contacts = 0;      // trials with an onset
  int detected = 0;      // fired at or after the onset
  int false_alarms = 0;  // fired before the onset, or in a trial without contact
  int misses = 0;        // a contact it never fired on
  int quiet = 0;         // trials without contact it stayed silent through
  double median_ms = 0, p95_ms = 0;  // of the detected ones
};
LatencySummary summarizeLatency(const std::vector<TrialFiring>& trials);

}  // namespace handover
