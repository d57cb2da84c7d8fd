#pragma once
// Sub-commands of `handover`. Each adds itself and its options (with their defaults, shown by --help) to
// the program's CLI::App and returns what runs it once the command line is parsed; that returns the
// process exit code. UsageError and InputError become a message and exit code 2 in main().
#include <CLI/CLI.hpp>

#include <functional>

namespace handover::cli {

using Command = std::function<int()>;

Command addFk(CLI::App& app);        // poses of the Panda's frames for a joint vector
Command addRender(CLI::App& app);    // one RGBD frame to PNG files
Command addReach(CLI::App& app);     // MPC drives the Panda to a TCP pose
Command addRun(CLI::App& app);       // one handover episode
Command addBench(CLI::App& app);     // a benchmark suite
Command addSweep(CLI::App& app);     // a parameter sweep
Command addVideo(CLI::App& app);     // methods side by side on one scenario
Command addReachability(CLI::App& app);  // the learned and the IK reachability of poses
Command addContactEval(CLI::App& app);   // the learned contact detector on a fresh held-out set
Command addPerceive(CLI::App& app);  // the vision stack on one frame
Command addConfig(CLI::App& app);    // every configuration key as YAML
Command addFeasibility(CLI::App& app);  // whether any grasp of a scenario can be reached
Command addExampleObject(CLI::App& app);  // an example mesh object, its object file and a scenario
Command addRobot(CLI::App& app);     // the real-robot program (mock or libfranka backend) on recorded frames

// `handover train ARGS`: runs handover-train ARGS from this program's folder (exit 2 if it was not built).
int runTrainer(int argc, char** argv);

}  // namespace handover::cli
