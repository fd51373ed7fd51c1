// xpmarl-eval: the paper's evaluation protocol (SPEC §6.2, §8, eval_protocol.h) for one or more models, each
// a --controller as xpmarl-sumo names it. Everything is checked before the first run (every model's policy
// file is loaded then, once); the runs run in --jobs parallel processes (eval_jobs.h) with the results of one.
// Writes the medians as Markdown on stdout (and --markdown), the report with every per-run value as JSON
// (--metrics-output), the per-run values as CSV (--runs-output) and the violin plots as PNG (--figures).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "core/error.h"
#include "eval_figures.h"
#include "eval_jobs.h"
#include "eval_protocol.h"
#include "io/atomic_file.h"
#include "io/paths.h"
#include "rl/torch_policy.h"
#include "run_session.h"

namespace {

namespace fs = std::filesystem;

// NAME[:POLICY] with NAME one of xpmarl-sumo's controllers; the rule-based baseline takes no policy.
CLI::Validator modelSpec() {
  return CLI::Validator(
      [](std::string& spec) {
        const std::size_t colon = spec.find(':');
        const std::string name = spec.substr(0, colon);
        if (std::string p = xpmarl::controllerNameProblem(name); !p.empty()) return p;
        if (colon == std::string::npos) return std::string();
        if (name == "rule") return std::string("'" + spec + "': the rule-based controller uses no policy");
        if (colon + 1 == spec.size()) return std::string("'" + spec + "': an empty POLICY");
        return std::string();
      },
      "");
}

// A directory that exists or can be created in an existing one.
CLI::Validator figuresDirectory() {
  return CLI::Validator(
      [](std::string& dir) {
        std::error_code ec;
        if (fs::is_directory(dir, ec)) return std::string();
        if (fs::exists(dir, ec)) return "'" + dir + "': not a directory";
        const std::string parent = fs::path(dir).lexically_normal().parent_path().string();
        if (!parent.empty() && !fs::is_directory(parent, ec))
          return "'" + dir + "': directory '" + parent + "' does not exist";
        return std::string();
      },
      "");
}

xpmarl::EvalModel modelOf(const std::string& spec, const std::string& models_dir, std::vector<std::string>& problems) {
  xpmarl::EvalModel m;
  m.label = spec;
  const std::size_t colon = spec.find(':');
  m.controller = spec.substr(0, colon);
  if (m.controller == "rule") return m;
  if (colon != std::string::npos) {
    m.policy = spec.substr(colon + 1);
  } else {
    m.policy = xpmarl::shippedPolicy(models_dir, m.controller);
    if (!xpmarl::isRegularFile(m.policy))
      problems.push_back("--controller " + spec + ": no trained policy '" + m.policy + "'; give " + m.controller +
                         ":FILE (or " + m.controller + ":random for untrained networks)");
  }
  return m;
}

void appendProblems(const std::function<void()>& check, std::vector<std::string>& problems) {
  try {
    check();
  } catch (const xpmarl::ConfigError& e) {
    problems.insert(problems.end(), e.problems.begin(), e.problems.end());
  }
}

int evaluate(int argc, char** argv) {
  xpmarl::EvalProtocol protocol;
  std::vector<std::string> controllers;
  std::string models_dir = xpmarl::defaultModelsDir();
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string metrics_output, markdown, runs_output, figures, reference_medians, run_jobs;
  bool quiet = false;

  CLI::App app("The paper's evaluation protocol: each model runs --runs episodes of the testing scenario with "
               "seeds 0..runs-1; per metric the largest and smallest run are dropped and the median (and mean) of "
               "the rest is reported. The medians are printed as a Markdown table.",
               "xpmarl-eval");
  xpmarl::configureApp(app);
  app.add_option("--controller", controllers,
                 "a model to evaluate (repeatable), NAME[:POLICY]: NAME as in xpmarl-sumo (rule, m1..m5), POLICY a "
                 "policy file or random; default: <models-dir>/NAME.pt")
      ->type_name("NAME[:POLICY]")
      ->default_str("")
      ->check(modelSpec());
  app.add_option("--runs", protocol.runs, "runs per model, seeds 0..runs-1 (at least 3: the max and min are dropped)")
      ->type_name("N")
      ->transform(xpmarl::integerAtLeast(3));
  app.add_option("--scenario", protocol.scenario, "the testing scenario (a name or a scenario JSON file)")
      ->type_name("NAME|FILE");
  app.add_option("--agents", protocol.agents, "CAVs per run (density); default: the scenario's")
      ->type_name("N")
      ->transform(xpmarl::integerAtLeast(1));
  app.add_option("--background", protocol.background, "SUMO-driven vehicles kept on the net")
      ->type_name("N")
      ->transform(xpmarl::integerAtLeast(0));
  app.add_flag("--sample-actions", protocol.sample_actions,
               "learned models: sample actions and priority scores (seeded per run) instead of the mode");
  app.add_flag("--stale-respawn-observation", protocol.stale_respawn_observation,
               "the reference's step order (SPEC §9.2) for every model");
  app.add_flag("--zero-slots", protocol.zero_slots,
               "an ablation: the decision actor of every model with action slots (m1, m3..m5) sees them held at "
               "zero, so it cannot use propagated actions (rule and m2 run as usual; the table marks the ablated)");
  app.add_option("--rule-lookahead", protocol.rule_lookahead,
                 "the rule-based models' pure-pursuit look-ahead along the path, in m (default: the baseline's 0.25)")
      ->type_name("M")
      ->check(xpmarl::numberAbove(0));
  app.add_option("--models-dir", models_dir, "where NAME.pt is looked up for a model without POLICY")
      ->type_name("DIR");
  app.add_option("--jobs", jobs, "runs in parallel, each worker a process with its own SUMO (default: the cores)")
      ->type_name("N")
      ->transform(xpmarl::integerAtLeast(1));
  app.add_option("--metrics-output", metrics_output, "the report as JSON, with every per-run value")
      ->type_name("FILE")
      ->check(xpmarl::outputFile());
  app.add_option("--markdown", markdown, "the Markdown table of medians")->type_name("FILE")->check(xpmarl::outputFile());
  app.add_option("--runs-output", runs_output, "the per-run values as CSV: model, seed, every metric")
      ->type_name("FILE")
      ->check(xpmarl::outputFile());
  CLI::Option* figures_option =
      app.add_option("--figures", figures,
                     "violin plots per metric as DIR/<metric>.png (created if needed), drawn by "
                     "evaluation/plot_eval.py with /usr/bin/python3 and matplotlib")
          ->type_name("DIR")
          ->check(figuresDirectory());
  app.add_option("--reference-medians", reference_medians,
                 "with --figures: reference medians per model as markers (format: evaluation/plot_eval.py)")
      ->type_name("FILE")
      ->check(xpmarl::inputFile())
      ->needs(figures_option);
  app.add_flag("--quiet", quiet, "no progress line");
  app.add_option("--run-jobs", run_jobs, "internal: run a worker's share of the runs")->group("");
  if (!xpmarl::parseArguments(app, argc, argv, std::cout)) return 0;
  xpmarl::useTorchThreads(1);  // one step is a few tiny passes: threads would only add overhead
  if (!run_jobs.empty()) return xpmarl::runEvaluationWorker(run_jobs);

  // Every problem before the first run.
  std::vector<std::string> problems;
  if (controllers.empty()) throw xpmarl::ConfigError({"give at least one --controller (rule, or m1..m5[:POLICY])"});
  for (const std::string& spec : controllers) protocol.models.push_back(modelOf(spec, models_dir, problems));
  if (protocol.rule_lookahead > 0 &&
      std::none_of(protocol.models.begin(), protocol.models.end(), [](const auto& m) { return m.controller == "rule"; }))
    problems.push_back("--rule-lookahead: no rule-based model to apply it to (--controller rule)");
  appendProblems(
      [&] {
        xpmarl::RunConfig c = xpmarl::runConfigFor(protocol, protocol.models.front(), 0);
        xpmarl::resolveScenario(c);
      },
      problems);
  std::unique_ptr<xpmarl::EvalRunner> runner;
  if (problems.empty()) appendProblems([&] { runner = std::make_unique<xpmarl::EvalRunner>(protocol); }, problems);
  if (!figures.empty())
    if (const std::string p = xpmarl::figuresProblem(reference_medians); !p.empty()) problems.push_back("--figures: " + p);
  if (!problems.empty()) throw xpmarl::ConfigError(problems);

  const auto t0 = std::chrono::steady_clock::now();
  const auto results = xpmarl::runEvaluation(protocol, *runner, jobs, quiet ? nullptr : &std::cerr);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json report = xpmarl::evalReport(protocol, results);
  const std::string md = xpmarl::evalMarkdown(report);
  std::cout << md;
  if (!metrics_output.empty()) xpmarl::writeFileAtomically(metrics_output, report.dump(2) + "\n");
  if (!markdown.empty()) xpmarl::writeFileAtomically(markdown, md);
  if (!runs_output.empty()) xpmarl::writeFileAtomically(runs_output, xpmarl::evalRunsCsv(report));
  if (!figures.empty()) {
    fs::create_directories(figures);
    // The script reads the CSV and the report: scratch copies beside the figures where they were not asked for,
    // removed after.
    std::string csv = runs_output, json = metrics_output;
    if (csv.empty()) {
      csv = (fs::path(figures) / ".runs.csv").string();
      xpmarl::writeFileAtomically(csv, xpmarl::evalRunsCsv(report));
    }
    if (json.empty()) {
      json = (fs::path(figures) / ".report.json").string();
      xpmarl::writeFileAtomically(json, report.dump());
    }
    xpmarl::drawFigures(csv, json, figures, reference_medians);
    if (runs_output.empty()) fs::remove(csv);
    if (metrics_output.empty()) fs::remove(json);
  }
  if (!quiet) {
    const int processes = std::min(jobs, static_cast<int>(protocol.models.size()) * protocol.runs);
    std::fprintf(stderr, "xpmarl-eval: %zu models x %d runs in %.1f s (%s)\n", protocol.models.size(), protocol.runs,
                 seconds, processes == 1 ? "in this process" : (std::to_string(processes) + " worker processes").c_str());
  }
  // Failed runs: the outputs above hold the others; the evaluation as a whole did not succeed.
  for (const auto& e : report.at("models"))
    for (const auto& f : e.at("failed_runs"))
      std::fprintf(stderr, "xpmarl-eval: error: %s seed %s: %s\n", e.at("model").get<std::string>().c_str(),
                   f.at("seed").dump().c_str(), xpmarl::failedRunLine(f).c_str());
  return report.at("failed_runs").get<int>() > 0 ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return xpmarl::runProgram("xpmarl-eval", [&] { return evaluate(argc, argv); });
}
