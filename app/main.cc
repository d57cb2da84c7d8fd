// handover: the command-line front end of the simulation and benchmark harness.
#include <iostream>
#include <map>
#include <string>

#include "app/cli_args.h"
#include "app/commands.h"
#include "controller/common/input_error.h"
#include "controller/common/write_file.h"

int main(int argc, char** argv) {
  using namespace handover;
  CLI::App app("handover: simulated human-to-robot handovers with a Franka Panda (MPC and baselines), and their "
               "benchmarks.\nExit codes: 0 success, 1 the handover failed (run), the pose was not reached (reach) or no grasp "
               "can be reached (feasibility), "
               "2 bad input, 3 an input/output or internal error.",
               "handover");
  app.require_subcommand(1);
  app.fallthrough(false);
  std::map<const CLI::App*, cli::Command> commands;
  std::string known;  // in the order of --help
  for (auto add : {cli::addRun, cli::addBench, cli::addSweep, cli::addVideo, cli::addRender, cli::addPerceive, cli::addReach, cli::addFeasibility, cli::addReachability, cli::addContactEval, cli::addExampleObject, cli::addRobot, cli::addFk, cli::addConfig}) {
    cli::Command command = add(app);
    const CLI::App* sub = app.get_subcommands([](CLI::App*) { return true; }).back();
    commands[sub] = std::move(command);
    known += (known.empty() ? "" : ", ") + sub->get_name();
  }
  const std::string name = argc > 1 ? argv[1] : "";
  // `handover train ...` is handover-train, the one program that links libtorch, beside this one.
  if (name == "train") return cli::runTrainer(argc, argv);
  if (argc < 2) {
    std::cerr << app.help();
    return 2;
  }
  bool is_command = false;
  for (const auto& [sub, command] : commands) is_command |= sub->get_name() == name;
  if (name[0] != '-' && !is_command) {
    std::cerr << "handover: unknown command '" << name << "' (known: " << known << "; handover --help)\n";
    return 2;
  }
  const std::string prefix = "handover" + (name.empty() || name[0] == '-' ? std::string() : " " + name) + ": ";
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << prefix << e.what() << "\n(" << (prefix.size() > 10 ? "handover " + name : std::string("handover"))
              << " --help lists the options)\n";
    return 2;
  }
  const CLI::App* chosen = app.get_subcommands().front();
  try {
    return commands.at(chosen)();
  } catch (const cli::UsageError& e) {
    std::cerr << prefix << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << prefix << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << prefix << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << prefix << "internal error: " << e.what() << "\n";
    return 3;
  }
}
