#pragma once
// Sub-commands of `handover`. Each returns the process exit code; UsageError and InputError are
// turned into a message and exit code 2 by main().

namespace handover::cli {

int runFk(int argc, char** argv);      // handover fk --q q1,...,q7
int runRender(int argc, char** argv);  // handover render --out DIR [--width W --height H]
int runReach(int argc, char** argv);
int runRun(int argc, char** argv);
int runBench(int argc, char** argv);  // handover bench --suite NAME --out DIR [--methods a,b] [--trials N] [--jobs N]    // handover run --scenario FILE --method NAME [--seed N] [--out DIR] [--record FILE.mp4]   // handover reach --target x,y,z,qw,qx,qy,qz [--record FILE.mp4]

}  // namespace handover::cli
