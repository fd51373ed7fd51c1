#include "core/seed.h"

namespace xpmarl {

std::uint64_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> path) {
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  std::uint64_t h = mix(seed);
  for (std::uint64_t p : path) h = mix(h ^ mix(p + 0x632be59bd9b4e019ULL));
  return h;
}

std::uint64_t episodeSeed(std::uint64_t seed, std::uint64_t episode) {
  return episode == 0 ? seed : deriveSeed(seed, {0x65706973ULL, episode});
}

}  // namespace xpmarl
