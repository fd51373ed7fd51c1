#include "rl/actor_forward.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace xpmarl {
namespace {

// y[r][o] = bias[o] + (fma chain over i of x[r][i] * w[i][o], from 0): the portable kernel.
void densePortable(const float* x, int rows, int in, int out, const float* w, const float* bias, float* y) {
  for (int r = 0; r < rows; ++r)
    for (int o = 0; o < out; ++o) {
      float acc = 0.f;
      for (int i = 0; i < in; ++i) acc = std::fma(x[r * in + i], w[i * out + o], acc);
      y[r * out + o] = bias[o] + acc;
    }
}

// The same numbers, eight outputs per vector: each lane runs the same fma chain as densePortable.
__attribute__((target("avx2,fma"))) void denseAvx2(const float* x, int rows, int in, int out, const float* w,
                                                   const float* bias, float* y) {
  const int blocks = out / 8;
  for (int r = 0; r < rows; r += 2) {
    const bool pair = r + 1 < rows;
    const float* x0 = x + r * in;
    const float* x1 = pair ? x0 + in : x0;
    for (int b = 0; b < blocks;) {
      if (!pair && b + 8 <= blocks) {  // 64 outputs of a single row: 8 accumulators, as many chains as a pair's
        const int o = b * 8;
        __m256 a0 = _mm256_setzero_ps(), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0;
        for (int i = 0; i < in; ++i) {
          const float* wi = w + i * out + o;
          const __m256 u = _mm256_set1_ps(x0[i]);
          a0 = _mm256_fmadd_ps(u, _mm256_loadu_ps(wi), a0);
          a1 = _mm256_fmadd_ps(u, _mm256_loadu_ps(wi + 8), a1);
          a2 = _mm256_fmadd_ps(u, _mm256_loadu_ps(wi + 16), a2);
          a3 = _mm256_fmadd_ps(u, _mm256_loadu_ps(wi + 24), a3);
          a4 = _mm256_fmadd_ps(u, _mm256_loadu_ps(wi + 32), a4);
          a5 = _mm256_fmadd_ps(u, _mm256_loadu_ps(wi + 40), a5);
          a6 = _mm256_fmadd_ps(u, _mm256_loadu_ps(wi + 48), a6);
          a7 = _mm256_fmadd_ps(u, _mm256_loadu_ps(wi + 56), a7);
        }
        const float* bo = bias + o;
        float* y0 = y + r * out + o;
        const __m256 acc[8] = {a0, a1, a2, a3, a4, a5, a6, a7};
        for (int k = 0; k < 8; ++k) _mm256_storeu_ps(y0 + 8 * k, _mm256_add_ps(_mm256_loadu_ps(bo + 8 * k), acc[k]));
        b += 8;
      } else if (b + 4 <= blocks) {  // 32 outputs of one or two rows: 8 accumulators
        const int o = b * 8;
        __m256 a0 = _mm256_setzero_ps(), a1 = a0, a2 = a0, a3 = a0, c0 = a0, c1 = a0, c2 = a0, c3 = a0;
        for (int i = 0; i < in; ++i) {
          const float* wi = w + i * out + o;
          const __m256 w0 = _mm256_loadu_ps(wi), w1 = _mm256_loadu_ps(wi + 8), w2 = _mm256_loadu_ps(wi + 16),
                       w3 = _mm256_loadu_ps(wi + 24);
          const __m256 u = _mm256_set1_ps(x0[i]), v = _mm256_set1_ps(x1[i]);
          a0 = _mm256_fmadd_ps(u, w0, a0);
          a1 = _mm256_fmadd_ps(u, w1, a1);
          a2 = _mm256_fmadd_ps(u, w2, a2);
          a3 = _mm256_fmadd_ps(u, w3, a3);
          c0 = _mm256_fmadd_ps(v, w0, c0);
          c1 = _mm256_fmadd_ps(v, w1, c1);
          c2 = _mm256_fmadd_ps(v, w2, c2);
          c3 = _mm256_fmadd_ps(v, w3, c3);
        }
        const float* bo = bias + o;
        float* y0 = y + r * out + o;
        _mm256_storeu_ps(y0, _mm256_add_ps(_mm256_loadu_ps(bo), a0));
        _mm256_storeu_ps(y0 + 8, _mm256_add_ps(_mm256_loadu_ps(bo + 8), a1));
        _mm256_storeu_ps(y0 + 16, _mm256_add_ps(_mm256_loadu_ps(bo + 16), a2));
        _mm256_storeu_ps(y0 + 24, _mm256_add_ps(_mm256_loadu_ps(bo + 24), a3));
        if (pair) {
          float* y1 = y0 + out;
          _mm256_storeu_ps(y1, _mm256_add_ps(_mm256_loadu_ps(bo), c0));
          _mm256_storeu_ps(y1 + 8, _mm256_add_ps(_mm256_loadu_ps(bo + 8), c1));
          _mm256_storeu_ps(y1 + 16, _mm256_add_ps(_mm256_loadu_ps(bo + 16), c2));
          _mm256_storeu_ps(y1 + 24, _mm256_add_ps(_mm256_loadu_ps(bo + 24), c3));
        }
        b += 4;
      } else {  // 8 outputs
        const int o = b * 8;
        __m256 a = _mm256_setzero_ps(), c = a;
        for (int i = 0; i < in; ++i) {
          const __m256 wv = _mm256_loadu_ps(w + i * out + o);
          a = _mm256_fmadd_ps(_mm256_set1_ps(x0[i]), wv, a);
          c = _mm256_fmadd_ps(_mm256_set1_ps(x1[i]), wv, c);
        }
        const __m256 bv = _mm256_loadu_ps(bias + o);
        _mm256_storeu_ps(y + r * out + o, _mm256_add_ps(bv, a));
        if (pair) _mm256_storeu_ps(y + (r + 1) * out + o, _mm256_add_ps(bv, c));
        b += 1;
      }
    }
  }
  // The outputs past the last block of 8 (all of the output layer's 4 or 2): the lanes are those outputs, whose
  // weights lie side by side for each input, and eight rows run at once so that their chains overlap (rows past
  // the end repeat the last one and are not stored). Each lane is the same fma chain as densePortable's.
  const int done = blocks * 8, rest = out - done;
  if (rest == 0) return;
  alignas(32) int lane_on[8];
  for (int k = 0; k < 8; ++k) lane_on[k] = k < rest ? -1 : 0;
  const __m256i mask = _mm256_load_si256(reinterpret_cast<const __m256i*>(lane_on));
  for (int r = 0; r < rows; r += 8) {
    const float* xr[8];
    for (int k = 0; k < 8; ++k) xr[k] = x + std::min(r + k, rows - 1) * in;
    __m256 acc[8];
    for (int k = 0; k < 8; ++k) acc[k] = _mm256_setzero_ps();
    for (int i = 0; i < in; ++i) {
      const __m256 wv = _mm256_maskload_ps(w + i * out + done, mask);
      for (int k = 0; k < 8; ++k) acc[k] = _mm256_fmadd_ps(_mm256_set1_ps(xr[k][i]), wv, acc[k]);
    }
    alignas(32) float lanes[8];
    for (int k = 0; k < 8 && r + k < rows; ++k) {
      _mm256_store_ps(lanes, acc[k]);
      for (int o = 0; o < rest; ++o) y[(r + k) * out + done + o] = bias[done + o] + lanes[o];
    }
  }
}

// One tile of the AVX-512 kernel: rows [r0, r0 + R) x outputs [o, o + 16 V), masked at the layer's last output
// (rows past the end repeat the last row and are not stored). R x V accumulators, each lane the same fma chain as
// densePortable's.
template <int R, int V>
__attribute__((target("avx512f"))) void tileAvx512(const float* x, int rows, int r0, int in, int out, int o,
                                                   const float* w, const float* bias, float* y) {
  __mmask16 mask[V];
#pragma GCC unroll 8
  for (int v = 0; v < V; ++v) {
    const int lanes = std::clamp(out - (o + 16 * v), 0, 16);
    mask[v] = static_cast<__mmask16>((1u << lanes) - 1u);
  }
  const float* xr[R];
#pragma GCC unroll 8
  for (int k = 0; k < R; ++k) xr[k] = x + std::min(r0 + k, rows - 1) * in;
  __m512 acc[R][V];
#pragma GCC unroll 8
  for (int k = 0; k < R; ++k)
#pragma GCC unroll 8
    for (int v = 0; v < V; ++v) acc[k][v] = _mm512_setzero_ps();
  for (int i = 0; i < in; ++i) {
    const float* wi = w + i * out + o;
    __m512 wv[V];
#pragma GCC unroll 8
    for (int v = 0; v < V; ++v) wv[v] = _mm512_maskz_loadu_ps(mask[v], wi + 16 * v);
#pragma GCC unroll 8
    for (int k = 0; k < R; ++k) {
      const __m512 u = _mm512_set1_ps(xr[k][i]);
#pragma GCC unroll 8
      for (int v = 0; v < V; ++v) acc[k][v] = _mm512_fmadd_ps(u, wv[v], acc[k][v]);
    }
  }
#pragma GCC unroll 8
  for (int k = 0; k < R; ++k) {
    if (r0 + k >= rows) continue;
#pragma GCC unroll 8
    for (int v = 0; v < V; ++v) {
      const __m512 b = _mm512_maskz_loadu_ps(mask[v], bias + o + 16 * v);
      _mm512_mask_storeu_ps(y + (r0 + k) * out + o + 16 * v, mask[v], _mm512_add_ps(b, acc[k][v]));
    }
  }
}

// The same numbers, sixteen outputs per vector: tiles of 4 rows x 32 outputs (the weights loaded once serve four
// rows), 2 rows x 64 or a single row x 128, eight accumulators each.
__attribute__((target("avx512f"))) void denseAvx512(const float* x, int rows, int in, int out, const float* w,
                                                    const float* bias, float* y) {
  for (int r = 0; r < rows;) {
    const int left = rows - r;
    if (left >= 3) {
      for (int o = 0; o < out; o += 32) tileAvx512<4, 2>(x, rows, r, in, out, o, w, bias, y);
      r += 4;
    } else if (left == 2) {
      for (int o = 0; o < out; o += 64) tileAvx512<2, 4>(x, rows, r, in, out, o, w, bias, y);
      r += 2;
    } else {
      for (int o = 0; o < out; o += 128) tileAvx512<1, 8>(x, rows, r, in, out, o, w, bias, y);
      r += 1;
    }
  }
}

bool cpuHas(ActorKernel kernel) {
  switch (kernel) {
    case ActorKernel::Avx512: return __builtin_cpu_supports("avx512f");
    case ActorKernel::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case ActorKernel::Portable: return true;
    case ActorKernel::Fastest: return true;
  }
  return false;
}

const char* kernelName(ActorKernel kernel) {
  switch (kernel) {
    case ActorKernel::Avx512: return "avx512";
    case ActorKernel::Avx2: return "avx2";
    case ActorKernel::Portable: return "portable";
    case ActorKernel::Fastest: return "fastest";
  }
  return "";
}

ActorKernel chosenKernel(ActorKernel asked) {
  if (asked != ActorKernel::Fastest) {
    if (!cpuHas(asked)) throw Error(std::string("actor: this CPU cannot run the ") + kernelName(asked) + " kernel");
    return asked;
  }
  for (ActorKernel k : {ActorKernel::Avx512, ActorKernel::Avx2})
    if (cpuHas(k)) return k;
  return ActorKernel::Portable;
}

void dense(ActorKernel kernel, const float* x, int rows, int in, int out, const float* w, const float* bias,
           float* y) {
  switch (kernel) {
    case ActorKernel::Avx512: denseAvx512(x, rows, in, out, w, bias, y); return;
    case ActorKernel::Avx2: denseAvx2(x, rows, in, out, w, bias, y); return;
    default: densePortable(x, rows, in, out, w, bias, y); return;
  }
}

}  // namespace

bool ActorForward::available(ActorKernel kernel) { return cpuHas(kernel); }

ActorForward::ActorForward(const std::vector<std::pair<Eigen::MatrixXf, Eigen::VectorXf>>& layers,
                           const NetworkConfig& config, ActorKernel kernel)
    : kernel_(chosenKernel(kernel)) {
  if (layers.size() < 2) throw Error("actor: needs at least one hidden layer and an output layer");
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const Eigen::MatrixXf& w = layers[l].first;
    const Eigen::VectorXf& b = layers[l].second;
    if (w.rows() != b.size() || (l > 0 && w.cols() != layers_.back().out))
      throw Error("actor: layer " + std::to_string(l) + " has shape " + std::to_string(w.rows()) + " x " +
                  std::to_string(w.cols()) + " with " + std::to_string(b.size()) + " biases, which does not chain");
    Layer L;
    L.in = static_cast<int>(w.cols());
    L.out = static_cast<int>(w.rows());
    L.weight_t.resize(static_cast<std::size_t>(L.in) * L.out);
    for (int i = 0; i < L.in; ++i)
      for (int o = 0; o < L.out; ++o) L.weight_t[static_cast<std::size_t>(i) * L.out + o] = w(o, i);
    L.bias.assign(b.data(), b.data() + b.size());
    widest_ = std::max(widest_, L.out);
    layers_.push_back(std::move(L));
  }
  if (layers_.back().out % 2 != 0) throw Error("actor: the output layer needs 2 x action_dim outputs");
  obs_dim_ = layers_.front().in;
  action_dim_ = layers_.back().out / 2;
  scale_shift_ = static_cast<float>(std::log(std::expm1(config.scale_bias_softplus - config.scale_offset)));
  scale_offset_ = static_cast<float>(config.scale_offset);
  scale_min_ = static_cast<float>(config.scale_min);
}

void ActorForward::forward(const float* obs, int rows, float* loc, float* scale) {
  if (rows <= 0) return;
  const std::size_t need = static_cast<std::size_t>(rows) * widest_;
  if (scratch_a_.size() < need) {
    scratch_a_.resize(need);
    scratch_b_.resize(need);
  }
  std::vector<float>& a = scratch_a_;
  std::vector<float>& b = scratch_b_;
  const float* x = obs;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Layer& L = layers_[l];
    dense(kernel_, x, rows, L.in, L.out, L.weight_t.data(), L.bias.data(), b.data());
    if (l + 1 < layers_.size()) {
      Eigen::Map<Eigen::ArrayXf> h(b.data(), static_cast<Eigen::Index>(rows) * L.out);
      h = h.tanh();
    }
    std::swap(a, b);
    x = a.data();
  }
  const int d = action_dim_;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < d; ++k) {
      loc[r * d + k] = x[r * 2 * d + k];
      const float raw = x[r * 2 * d + d + k] + scale_shift_;
      const float softplus = raw > 20.f ? raw : std::log1p(std::exp(raw));  // torch's softplus, threshold 20
      scale[r * d + k] = std::max(softplus + scale_offset_, scale_min_);
    }
}

}  // namespace xpmarl
