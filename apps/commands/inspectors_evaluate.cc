#include <iostream>

#include "commands.h"
#include "output_roles.h"
#include "number_checks.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/inspectors/evaluation.h"

namespace steadymap::cli {

void add_evaluate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate", "ATE / RPE of an estimated trajectory against a reference (TUM files)");
  struct Args {
    std::string estimate, reference;
    EvaluationConfig config;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  reads(cmd->add_option("--estimate", args->estimate, "Estimated trajectory (TUM)"))->required();
  reads(cmd->add_option("--reference", args->reference, "Reference (ground-truth) trajectory (TUM), interpolated at the estimate stamps"))->required();
  checked(cmd->add_option("--convergence-threshold", args->config.convergence_threshold, "Converged when the error stays below this [m]"), {0, 1e6, "m", /*lo_open=*/true})
      ->capture_default_str();
  checked(cmd->add_option("--convergence-window", args->config.convergence_window, "... for at least this long [s]"), {0, 1e6, "s"})->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args] {
    const EvaluationResult r = evaluate_trajectory(read_tum(args->estimate), read_tum(args->reference), args->config);
    std::cout << (args->json ? evaluation_to_json(r) + "\n" : evaluation_to_text(r));
  });
}

}  // namespace steadymap::cli
