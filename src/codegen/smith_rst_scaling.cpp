// src/codegen/smith_rst_scaling.cpp -- q31_scaling() of the 2DOF Smith predictor in its own
// structure (runtime::SmithRst; codegen/q31_scaling.hpp).  Its Q31 code holds two runtime::Rst
// blocks (c_codegen.hpp smith_rst_blocks()), so the loop-peak scaler of q31_scaling.cpp runs on
// each, unchanged: the law on (r, y_c) -- the recorded r, and y_c = y + ym_k - ym_{k-d} with ym the
// model driven by the recorded u_a -- and the model on (u_a, 0), whose output side is ym's (units
// of y_full_scale) and whose input side is u's (units of u_full_scale).  y_full_scale then holds
// r, y_c and every product and partial sum of the model, u_full_scale every term of the law and
// its headroom rule; both are refined together, since each bounds the other's gains.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "twodof/codegen/q31_scaling.hpp"

namespace twodof::codegen {

Q31Scaling q31_scaling(const SmithRstRuntimeParams& p, const std::vector<double>& r, const std::vector<double>& y,
                       const std::vector<double>& ua, double y_full_scale) {
  if (r.size() != y.size() || r.size() != ua.size() || r.empty())
    throw std::invalid_argument("loop: r, y and u_a must be non-empty and of equal length");
  if (p.A.size() < 2 || p.B.size() != p.A.size() || p.A[0] == 0.0)
    throw std::invalid_argument("A: the model needs degree 1 or more, A[0] != 0 and B of as many coefficients");
  const SmithRstBlocks b = smith_rst_blocks(p);
  // ym_k of A ym = B u_a (B[0] = 0: from past u_a only), ym_next = ym_{k+1}; y_c
  const std::size_t n = r.size(), nA = p.A.size() - 1;
  std::vector<double> ym(n + 1, 0.0), yc(n), zero(n, 0.0), next(n);
  for (std::size_t k = 1; k <= n; ++k) {
    double v = 0.0;
    for (std::size_t i = 1; i <= nA && i <= k; ++i) v += p.B[i] * ua[k - i] - p.A[i] * ym[k - i];
    ym[k] = v / p.A[0];
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t d = static_cast<std::size_t>(p.d);
    yc[k] = y[k] + (ym[k] - (k >= d ? ym[k - d] : 0.0));
    next[k] = ym[k + 1];
  }
  Q31Scaling law, model;
  double ys = y_full_scale;
  for (int pass = 0; pass < 8; ++pass) {
    law = q31_scaling(b.law, r, yc, ua, ys);  // ys = 0: computed from r, y_c
    model = q31_scaling(b.model, ua, zero, next, law.u_full_scale);
    const double need = std::fmax(law.y_full_scale, model.u_full_scale);
    if (y_full_scale > 0.0 || need == ys) break;
    ys = need;
  }
  Q31Scaling s = law;
  if (model.u_peak > s.y_peak) {
    s.y_peak = model.u_peak;
    s.y_peak_of = "the model's " + model.u_peak_of;
  }
  if (y_full_scale <= 0.0) s.y_full_scale = std::fmax(law.y_full_scale, model.u_full_scale);
  return s;
}

}  // namespace twodof::codegen
