#pragma once
// Seed derivation, the one way every component gets its own random stream from a run seed (DESIGN
// "Determinism"): a splitmix64 chain over the run seed and a path of indices, e.g. (iteration, fragment,
// stream). Different paths give unrelated streams; the same path always gives the same seed.
#include <cstdint>
#include <initializer_list>

namespace xpmarl {

std::uint64_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> path);

// The reset seed of episode k of a run (or of a training fragment) with the given seed: the seed itself for
// the first episode, a derived one after it. xpmarl-sumo and the rollout collector both use it, so a fragment
// and an xpmarl-sumo run with the fragment's seed reset alike.
std::uint64_t episodeSeed(std::uint64_t seed, std::uint64_t episode);

}  // namespace xpmarl
