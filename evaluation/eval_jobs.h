#pragma once
// Where the runs of an evaluation run: in this process, or in parallel worker processes (libsumo holds one
// simulation per process). A worker is this program started again (fork + exec of /proc/self/exe) with the
// hidden option `--run-jobs SPEC`: SPEC is a JSON file with the protocol, the worker's index and the number of
// workers; worker k runs the (model, seed) pairs k, k + jobs, k + 2 jobs, ... of the list in model-then-seed
// order and writes each run (toJson(EvalRun)) into the directory beside SPEC. The parent reads them back in
// protocol order, so the results are those of one process whatever `jobs` is.
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval_protocol.h"

namespace xpmarl {

// results[m][seed], as evalReport takes them. With jobs == 1 the runs run in this process, on `runner`
// (built from the same protocol); otherwise in min(jobs, runs) worker processes. progress: where the progress
// line goes (nullptr: none). Throws Error if a worker fails (the others are stopped first).
std::vector<std::vector<EvalRun>> runEvaluation(const EvalProtocol& protocol, const EvalRunner& runner,
                                                 int jobs, std::ostream* progress);

// The worker's side of `--run-jobs SPEC`. Returns the exit code.
int runEvaluationWorker(const std::string& spec_path);

}  // namespace xpmarl
