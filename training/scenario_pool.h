#pragma once
// Generated networks in training (issue 16): a config's "pools" become members of its scenario mixture. Each
// pool member is an xpmarl-generate scenario (sumo_net/xpmarl_generate.py) made once, at the start of a run, in
// RUN_DIR/pools/<type>_s<seed>/ and reused by a resumed run (the run folder's config.json already lists the
// members by file). Pool seeds are the config's own: keep them apart from the seeds evaluations generate with.
#include <iosfwd>
#include <string>

#include "train_config.h"

namespace xpmarl {

// Generates what is missing (a folder is written under a temporary name and renamed when complete, so a
// killed generation leaves nothing that looks finished), appends one mixture member per network with weight
// pool.weight / pool.count, clears config.pools, and writes RUN_DIR/pools/pools.json (the pool specs, seeds
// and folders). Throws Error naming the pool and xpmarl-generate's message when a network cannot be made.
void expandPools(TrainConfig& config, const std::string& run_dir, std::ostream* log);

}  // namespace xpmarl
