#pragma once
// The worker's side of parallel rollouts: `xpmarl-train worker --learner HOST:PORT [--secret-file FILE]`.
// Connects (retrying for up to 60 s), answers the learner's challenge when it has the secret
// (rollout_auth.h), says hello, then collects the fragments it is asked for with the learner's config and
// weights (received as bytes) until the learner closes the connection. Everything else a fragment needs (the
// scenarios' network and route files, generated pools) is read from this machine by the paths in the config,
// so a worker elsewhere runs in a checkout at the same path with the run's pools copied (docs/TRAINING.md).
#include <iosfwd>
#include <string>

namespace xpmarl {

// Returns the process exit code: 0 when the learner is done, 1 on an error (logged as one line).
int runRolloutWorker(const std::string& learner, const std::string& secret_file, std::ostream& log);

}  // namespace xpmarl
