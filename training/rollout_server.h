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
//
// Who may connect (rollout_auth.h): on any address but loopback the learner needs a secret (secret_file) and
// opens every connection with a challenge; a peer that answers wrongly, sends anything else first, or sends a
// first frame over 4 KiB is closed with a logged reason before the learner reads another frame or sends it
// anything. Every connection must say hello within handshake_timeout_seconds; at most max_pending_handshakes
// connections wait for theirs at a time (more are closed at once), so silent peers cannot crowd out workers.
// A collection with no connected worker for worker_wait_seconds fails (Error) rather than waiting forever.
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
  double task_timeout_seconds = 300;    // > 0; one fragment takes well under a second on this machine
  std::string secret_file;              // empty: no handshake (loopback only)
  double handshake_timeout_seconds = 10;
  int max_pending_handshakes = 16;
  // > 0: collect() throws once no worker has been connected (said hello) for this long while fragments are
  // pending, so a learner whose workers never come (wrong address, a firewall, none started) ends with an
  // error instead of waiting forever. Started workers that keep dying end it sooner (their restart count).
  double worker_wait_seconds = 600;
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

}  // namespace xpmarl
