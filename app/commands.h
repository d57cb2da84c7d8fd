#pragma once
// Sub-commands of `handover`. Each returns the process exit code; UsageError and InputError are
// turned into a message and exit code 2 by main().

namespace handover::cli {

int runFk(int argc, char** argv);      // handover fk --q q1,...,q7
int runRender(int argc, char** argv);  // handover render --out DIR [--scenario FILE] [--width W --height H]
int runReach(int argc, char** argv);   // handover reach --target x,y,z,qw,qx,qy,qz [--record FILE.mp4]
int runRun(int argc, char** argv);     // handover run --scenario FILE --method NAME [--seed N] [--out DIR]
int runBench(int argc, char** argv);   // handover bench --suite NAME --out DIR [--methods a,b] [--jobs N]
int runConfig(int argc, char** argv);
int runPerceive(int argc, char** argv);  // handover perceive --scenario FILE --out DIR [--at S] [--width W --height H]  // handover config [--config FILE]

}  // namespace handover::cli
