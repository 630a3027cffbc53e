#pragma once
// src/codegen/runtime_params.hpp -- (private to the codegen layer) the runtime's parameters of
// codegen's RstRuntimeParams and SmithRuntimeParams, which fix their sizes at compile time:
// runtime::RstParams<N> with the one dispatch from an RST's degree to its order N, and
// runtime::SmithParams<kSmithMaxTaps>; shared by the emitter (c_codegen.cpp) and the Q31 scaler
// (q31_scaling.cpp), so both run the very controller the code repeats.
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "twodof/codegen/c_codegen.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"

namespace twodof::codegen::detail {

template <int N>
runtime::RstParams<N> rst_params_n(const RstRuntimeParams& spec) {
  runtime::RstParams<N> p;
  const auto pad = [](const std::vector<double>& v, double* out, const char* what) {
    if (static_cast<int>(v.size()) > N + 1)
      throw std::invalid_argument(std::string(what) + ": degree exceeds deg R (not causal)");
    const int off = N + 1 - static_cast<int>(v.size());
    for (int i = 0; i <= N; ++i) out[i] = i < off ? 0.0 : v[i - off];
  };
  pad(spec.R, p.R, "R");
  pad(spec.S, p.S, "S");
  pad(spec.T, p.T, "T");
  if (!spec.Ao.empty()) {
    if (static_cast<int>(spec.Ao.size()) != N + 1)
      throw std::invalid_argument("Ao: degree must equal deg R = " + std::to_string(N));
    pad(spec.Ao, p.Ao, "Ao");
  }
  p.Ts = spec.Ts; p.u_min = spec.u_min; p.u_max = spec.u_max;
  p.y_full_scale = spec.y_full_scale; p.u_full_scale = spec.u_full_scale;
  p.anti_windup = spec.anti_windup;
  p.form = spec.form;
  return p;
}

// f(std::integral_constant<int, N>{}) for the RST order N = deg: runtime::Rst<T, N> takes its
// order at compile time, so every use of it in codegen goes through this one dispatch.
template <int N = 0, class F>
decltype(auto) with_rst_order(int deg, F&& f) {
  if (deg > 16) throw std::invalid_argument("R: degree " + std::to_string(deg) + " exceeds codegen's limit of 16");
  if constexpr (N < 16)
    if (deg != N) return with_rst_order<N + 1>(deg, std::forward<F>(f));
  return f(std::integral_constant<int, N>{});
}

/// Codegen's limits of the Smith tap form: taps per list, largest lag (runtime::Smith's
/// capacity is kSmithMaxLag + 1 on the host; the emitted rings the power of two above the
/// largest lag).
constexpr int kSmithMaxTaps = 64, kSmithMaxLag = 1023;
using SmithParamsMax = runtime::SmithParams<kSmithMaxTaps>;
using SmithMax = runtime::Smith<double, kSmithMaxTaps, kSmithMaxLag + 1>;

/// runtime::SmithParams of sp (on the heap: 4 x 64 taps); max_lag is its largest lag.  Throws
/// std::invalid_argument naming the list beyond codegen's limits.
inline std::unique_ptr<SmithParamsMax> smith_params(const SmithRuntimeParams& sp, int& max_lag) {
  auto rp = std::make_unique<SmithParamsMax>();
  max_lag = 0;
  const auto fill = [&](const std::vector<runtime::SmithTap>& v, runtime::SmithTap* out, int& n, const char* what) {
    if (v.size() > static_cast<std::size_t>(kSmithMaxTaps))
      throw std::invalid_argument(std::string(what) + ": more than " + std::to_string(kSmithMaxTaps) + " taps");
    for (const runtime::SmithTap& t : v) {
      if (t.lag > kSmithMaxLag)
        throw std::invalid_argument(std::string(what) + ": lag " + std::to_string(t.lag) +
                                    " exceeds codegen's limit of " + std::to_string(kSmithMaxLag));
      max_lag = std::max(max_lag, t.lag);
      out[n++] = t;
    }
  };
  fill(sp.F, rp->F, rp->nF, "F");
  fill(sp.H, rp->H, rp->nH, "H");
  fill(sp.G, rp->G, rp->nG, "G");
  fill(sp.GT, rp->GT, rp->nGT, "GT");
  rp->Ts = sp.Ts; rp->u_min = sp.u_min; rp->u_max = sp.u_max;
  rp->y_full_scale = sp.y_full_scale; rp->u_full_scale = sp.u_full_scale;
  rp->anti_windup = sp.anti_windup;
  return rp;
}

}  // namespace twodof::codegen::detail
