#pragma once
// Sub-commands of `handover`. Each returns the process exit code; UsageError and InputError are
// turned into a message and exit code 2 by main().

namespace handover::cli {

int runFk(int argc, char** argv);      // handover fk --q q1,...,q7
int runRender(int argc, char** argv);  // handover render --out DIR [--width W --height H]

}  // namespace handover::cli
