// handover: the command-line front end of the simulation and benchmark harness.
#include <cstring>
#include <iostream>
#include <string>

#include "app/cli_args.h"
#include "app/commands.h"
#include "benchmarks/harness/write_file.h"
#include "controller/common/input_error.h"

namespace {

constexpr const char* kUsage =
    "usage: handover <command> [options]\n"
    "commands:\n"
    "  fk     --q q1,q2,q3,q4,q5,q6,q7       poses of flange, hand and TCP in the base frame (JSON)\n"
    "  render --out DIR [--scenario FILE] [--view x,y,z,tx,ty,tz] [--width W] [--height H] [--shadows 0|1]\n"
    "                                        colour PNG, depth PNG (uint16 mm), segmentation of the scene; with a\n"
    "                                        scenario, the human holds its object at the handover pose\n"
    "  reach  --target x,y,z,qw,qx,qy,qz [--record FILE.mp4] [--timeout S] [--config episode.yaml]\n"
    "                                        MPC drives the simulated Panda from home to the TCP pose (JSON result;\n"
    "                                        exit 1 if not reached before the timeout)\n"
    "  run    --scenario FILE --method NAME [--seed N] [--out DIR] [--record FILE.mp4] [--config episode.yaml]\n"
    "         [--perception vision|oracle]\n"
    "                                        one handover episode; methods: mpc, mpc-r, mpc-goalset, yang2021,\n"
    "                                        yang2021-r; writes DIR/episode.json (exit 1 if the handover failed)\n"
    "  bench  --suite location|rotation|household|smoke|perception --out DIR [--methods a,b,...] [--trials N]\n"
    "         [--successes K] [--jobs N] [--config episode.yaml] [--perception vision|oracle] [--quiet 1]\n"
    "                                        the paper's protocol: trials per configuration until K successes (cap\n"
    "                                        N), episodes in parallel, resumable; summary.md/.csv per method\n"
    "  perceive --scenario FILE --out DIR [--at S] [--width W] [--height H] [--config episode.yaml] [--execute 1]\n"
    "                                        the vision stack once on the frame at the handover pose (or --at):\n"
    "                                        masks, object cloud, grasps, per-stage ms, IoU against the renderer\n"
    "  config [--config episode.yaml]        every key of the run configuration (defaults, or with the file's\n"
    "                                        values) as YAML\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace handover;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try {
    if (command == "fk") return cli::runFk(argc, argv);
    if (command == "render") return cli::runRender(argc, argv);
    if (command == "reach") return cli::runReach(argc, argv);
    if (command == "run") return cli::runRun(argc, argv);
    if (command == "bench") return cli::runBench(argc, argv);
    if (command == "config") return cli::runConfig(argc, argv);
    if (command == "perceive") return cli::runPerceive(argc, argv);
    std::cerr << "handover: unknown command '" << command << "'\n" << kUsage;
    return 2;
  } catch (const cli::UsageError& e) {
    std::cerr << "handover " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "handover " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "handover " << command << ": " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "handover " << command << ": internal error: " << e.what() << "\n";
    return 3;
  }
}
