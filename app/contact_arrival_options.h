#pragma once
// How the contact dataset's arms arrive at the standoff (contact_dataset.h), as `handover train contact`
// and `handover contact-eval` both take it: the held-out set is made as the training set is.
#include <CLI/CLI.hpp>

#include "benchmarks/harness/contact_dataset.h"

namespace handover {

inline void addContactArrivalOptions(CLI::App& app, ContactDatasetOptions& d) {
  app.add_option("--moving-start", d.moving_start, "fraction of trials whose line starts at the Grasp state's standoff "
                                                   "tolerance with the arm still moving (the others from rest)")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--method-arrival", d.method_arrival, "of the moving-start trials, the fraction whose arm comes from home "
                                                       "on a method's own approach (MPC or RMPflow, half each)")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
}

}  // namespace handover
