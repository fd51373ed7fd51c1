// xpmarl-imitate: behaviour cloning of the rule-based controller into a policy file, the start of a training
// run (a training config's initial_policy). Not a learned driver by itself: see training/imitation_run.h.
//   xpmarl-imitate --config FILE --out DIR [--iterations K] [--epochs E] [--lr X] [--student-drives-from K]
//                  [--stop-weight W] [--threads N]
// Exit codes: 0 done, 2 bad input or a failure the project reports (one line on stderr), 3 an internal error.
#include <iostream>
#include <string>

#include "cli.h"
#include "imitation_run.h"
#include "train_config.h"

namespace {

int imitate(int argc, char** argv) {
  std::string config_path;
  xpmarl::ImitationOptions options;
  options.progress = &std::cout;
  CLI::App app("Behaviour cloning of the rule-based controller on a training config's scenarios: writes DIR/policy.pt, "
               "a start for xpmarl-train (the config's initial_policy); only the decision actor learns.",
               "xpmarl-imitate");
  xpmarl::configureApp(app);
  app.add_option("--config", config_path, "training config: its model, seed, scenario mixture, frames per iteration, "
                                          "ppo.minibatch, ppo.max_grad_norm and network")
      ->type_name("FILE")
      ->required()
      ->check(xpmarl::inputFile());
  app.add_option("--out", options.out_dir, "new directory (policy.pt, imitation.csv, config.json, imitation.json)")
      ->type_name("DIR")
      ->required();
  app.add_option("--iterations", options.iterations, "iterations of teacher fragments (default 20)")
      ->type_name("K")
      ->transform(xpmarl::integerAtLeast(1));
  app.add_option("--epochs", options.epochs,
                 "minibatches per iteration, in batches' worth, drawn from all fragments so far (default 10)")
      ->type_name("E")
      ->transform(xpmarl::integerAtLeast(1));
  app.add_option("--lr", options.lr, "Adam learning rate, constant (default 0.001)")
      ->type_name("X")
      ->transform(xpmarl::numberAbove(0));
  app.add_option("--student-drives-from", options.student_drives_from,
                 "from this iteration on the policy drives and the teacher only labels its states (DAgger; default "
                 "1; >= --iterations: the teacher always drives)")
      ->type_name("K")
      ->transform(xpmarl::integerAtLeast(0));
  app.add_option("--stop-weight", options.stop_weight,
                 "weight of the agent-steps where the teacher stops (speed command below 0.05 m/s) in the likelihood "
                 "(default 1: unweighted; they are 1-8 % of the steps)")
      ->type_name("W")
      ->transform(xpmarl::numberAbove(0));
  app.add_option("--threads", options.threads, "LibTorch threads (default: the config's torch_threads)")
      ->type_name("N")
      ->default_str("")
      ->transform(xpmarl::integerAtLeast(1));
  if (!xpmarl::parseArguments(app, argc, argv, std::cout)) return 0;
  for (int i = 0; i < argc; ++i) options.command_line += (i ? " " : "") + std::string(argv[i]);
  xpmarl::runImitation(xpmarl::loadTrainConfig(config_path), options);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-imitate", [&] { return imitate(argc, argv); }, 3);
}
