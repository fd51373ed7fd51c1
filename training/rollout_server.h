#pragma once
// The learner's side of parallel rollouts: a TCP listener (Boost.Asio), the worker processes it starts
// (fork/exec of `xpmarl-train worker --learner 127.0.0.1:PORT`), and the collection of one iteration's
// fragments over them. Workers started by hand on other machines connect to the same port.
//
// Per iteration the learner sends each worker the current weights (tagged with a version) before its first
// task, hands out fragment indices one at a time and keeps a fragment only if its version, iteration and
// index are the ones that worker was asked for. A connection that sends a malformed, oversized or unexpected
// frame is closed with a logged reason; a connection that drops takes its task back to the queue (the partial
// fragment is lost), and a started worker that exits is restarted. A worker that holds a task longer than
// task_timeout_seconds (hung, stopped, or on a dead link) is treated as dropped: its connection is closed, a
// started worker is killed (and so restarted), and the task goes back to the queue. Since a fragment is a pure function of the
// weights and (seed, iteration, index) (train_config.h), the batch is the same whichever worker collects what.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "fragment.h"
#include "train_config.h"

namespace xpmarl {

class PolicySet;

struct RolloutServerDef {
  std::string listen = "127.0.0.1:0";  // ADDR:PORT; port 0 picks a free one
  int workers = 2;                      // worker processes to start and keep alive (0: only remote ones)
  std::string program;                  // the xpmarl-train executable to start workers from
  std::string scratch_dir;              // where the weights file is written for sending
  double task_timeout_seconds = 300;    // > 0; one fragment takes well under a second on this machine
};

class RolloutServer {
 public:
  RolloutServer(const TrainConfig& config, const RolloutServerDef& def, std::ostream* log);
  ~RolloutServer();  // closes connections, stops and reaps the started workers
  std::vector<Fragment> collect(const PolicySet& policies, std::uint64_t version, int iteration);
  int port() const;
  int restarts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `xpmarl-train worker --learner HOST:PORT`: connects (retrying for up to 60 s), then serves tasks until the
// learner closes the connection. Returns the process exit code.
int runRolloutWorker(const std::string& learner, std::ostream& log);

}  // namespace xpmarl
