#pragma once
// Which kernels the BLAS under LibTorch runs: part of a training run's arithmetic (the update's matrix products),
// so xpmarl-train records it in run.json at the start and at every resume. OpenBLAS picks its kernels when it
// loads, from the CPU or from OPENBLAS_CORETYPE (docs/TRAINING.md, "BLAS kernels").
#include <string>

namespace xpmarl {

// OpenBLAS's name for the kernels it runs ("Haswell", "SkylakeX", ...), or "" where the BLAS is not OpenBLAS.
std::string blasCoreName();

}  // namespace xpmarl
