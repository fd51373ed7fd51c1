#include "rl/blas_core.h"

#include <dlfcn.h>

namespace xpmarl {

std::string blasCoreName() {
  using CoreName = char* (*)();
  const auto fn = reinterpret_cast<CoreName>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  const char* name = fn ? fn() : nullptr;
  return name ? std::string(name) : std::string();
}

}  // namespace xpmarl
