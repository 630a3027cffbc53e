// src/design/h2hinf_pi.cpp -- mixed H2/H-inf 2DOF PI of 003_16b843c326634719.txt
// (eq 5, 7, 11-15, 18-34; see the header for the structure of the sweep).
#include "twodof/design/h2hinf_pi.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "twodof/analysis/norms.hpp"
#include "twodof/design/spectral_factor.hpp"
#include "kept_values.hpp"

namespace twodof {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;
/// The default bandwidth limit w_max in units of the plant's w_P (see PiRegionBox).
constexpr double kBandwidthFactor = 4.0;

std::string num_str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// Ascending-power copy of a polynomial's coefficients.
std::vector<double> asc(const Polynomial& p) { return p.ascending(); }

std::vector<double> mul_asc(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

Polynomial from_asc(std::vector<double> a) {
  std::reverse(a.begin(), a.end());
  return Polynomial(std::move(a));
}

cd eval_asc(const std::vector<double>& a, cd x) {
  cd y = 0.0;
  for (std::size_t k = a.size(); k-- > 0;) y = y * x + a[k];
  return y;
}

/// Strict Hurwitz test by the Routh array (eq 15: the paper's Routh-Hurwitz region).
/// c: ascending coefficients, c[n] != 0.
bool routh_hurwitz(const double* c, int n) {
  if (n > 38) return false;
  const double lead = c[n];
  // Necessary: every coefficient has the leading one's sign (rejects most unstable gains
  // before the array is built).
  for (int k = 0; k < n; ++k)
    if (!(c[k] / lead > 0.0)) return false;
  // Rows of the Routh array from the highest power down, the last two kept (x: c_n, c_{n-2},
  // ..., y: c_{n-1}, c_{n-3}, ..., zero beyond); every first-column entry must be positive.
  double ra[21] = {}, rb[21] = {};
  double *x = ra, *y = rb;
  const int len = n / 2 + 1;
  for (int i = 0; 2 * i <= n; ++i) x[i] = c[n - 2 * i] / lead;
  for (int i = 0; 2 * i + 1 <= n; ++i) y[i] = c[n - 1 - 2 * i] / lead;
  for (int row = 1; row <= n; ++row) {
    if (!(y[0] > 0.0)) return false;
    const double m = x[0] / y[0];
    for (int i = 0; i + 1 < len; ++i) x[i] = x[i + 1] - m * y[i + 1];  // the next row, over x
    x[len - 1] = 0.0;
    std::swap(x, y);
  }
  return true;
}

/// Squared H2 norms (ISE) of x/a for several numerators x sharing one Hurwitz denominator a,
/// by the polynomial method: x(s) y(-s) = a(s) f(-s) + a(-s) f(s), ||.||^2 = f_{n-1}/a_n.
/// This is the allocation-free kernel of the sweep (cross-checked against the analysis
/// layer's h2norm in tests/design/test_h2hinf_pi.cpp).
class IseSolver {
 public:
  /// a: ascending coefficients of the denominator (degree n >= 1).
  void factor(const std::vector<double>& a) {
    n_ = static_cast<int>(a.size()) - 1;
    an_ = a.back();
    m_.assign(static_cast<std::size_t>(n_ * n_), 0.0);
    // Row i (power s^(2i)): sum_j 2 (-1)^j a_{2i-j} f_j.
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) {
        const int k = 2 * i - j;
        if (k < 0 || k > n_) continue;
        m_[static_cast<std::size_t>(i * n_ + j)] = 2.0 * ((j % 2) ? -1.0 : 1.0) * a[static_cast<std::size_t>(k)];
      }
    }
    // ||x/a||^2 = f_{n-1}/a_n is linear in the right-hand side: f_{n-1} = l . rhs with
    // M^T l = e_{n-1}.  One solve per denominator (Gaussian elimination with partial
    // pivoting on M^T), then every inner product is a dot product.
    mt_.assign(static_cast<std::size_t>(n_ * n_), 0.0);
    for (int r = 0; r < n_; ++r)
      for (int c = 0; c < n_; ++c) mt_[static_cast<std::size_t>(r * n_ + c)] = at(c, r);
    l_.assign(static_cast<std::size_t>(n_), 0.0);
    l_[static_cast<std::size_t>(n_ - 1)] = 1.0;
    auto T = [&](int r, int c) -> double& { return mt_[static_cast<std::size_t>(r * n_ + c)]; };
    ok_ = true;
    for (int col = 0; col < n_; ++col) {
      int p = col;
      for (int r = col + 1; r < n_; ++r)
        if (std::abs(T(r, col)) > std::abs(T(p, col))) p = r;
      if (T(p, col) == 0.0) {
        ok_ = false;
        return;
      }
      if (p != col) {
        for (int c = 0; c < n_; ++c) std::swap(T(p, c), T(col, c));
        std::swap(l_[static_cast<std::size_t>(p)], l_[static_cast<std::size_t>(col)]);
      }
      for (int r = col + 1; r < n_; ++r) {
        const double f = T(r, col) / T(col, col);
        if (f == 0.0) continue;
        for (int c = col; c < n_; ++c) T(r, c) -= f * T(col, c);
        l_[static_cast<std::size_t>(r)] -= f * l_[static_cast<std::size_t>(col)];
      }
    }
    for (int r = n_ - 1; r >= 0; --r) {
      double v = l_[static_cast<std::size_t>(r)];
      for (int c = r + 1; c < n_; ++c) v -= T(r, c) * l_[static_cast<std::size_t>(c)];
      l_[static_cast<std::size_t>(r)] = v / T(r, r);
    }
    for (double& v : l_) v /= an_;
  }
  bool ok() const { return ok_; }
  /// (1/2pi) int x(jw) y(-jw)/|a(jw)|^2 dw (symmetric bilinear form); deg x, y < n.
  double inner(const std::vector<double>& x, const std::vector<double>& y) const {
    // Row i of the right-hand side is the s^(2i) coefficient of (x(s) y(-s) + x(-s) y(s))/2.
    double v = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (std::size_t j = (i % 2); j < y.size(); j += 2) {  // i + j even
        const std::size_t k = (i + j) / 2;
        if (k >= static_cast<std::size_t>(n_)) break;
        v += ((j % 2) ? -1.0 : 1.0) * x[i] * y[j] * l_[k];
      }
    }
    return v;
  }

 private:
  double& at(int r, int c) { return m_[static_cast<std::size_t>(r * n_ + c)]; }
  int n_ = 0;
  double an_ = 1.0;
  bool ok_ = false;
  std::vector<double> m_, mt_, l_;
};

/// The plant data of one design problem, in ascending coefficients.
struct Problem {
  std::vector<double> n, d0, n0, d00;  ///< P = n/d0, P0 = n0/d00
  bool same_den = true;                ///< d00 == d0: the load enters where P's poles are
  double k1 = 1.0, k2 = 1.0;
  // dc = d0 s + n (Kwp s + Ki), degree N = deg d0 + 1.
  std::vector<double> dc(double Kwp, double Ki) const {
    std::vector<double> c;
    dc_into(Kwp, Ki, c);
    return c;
  }
  void dc_into(double Kwp, double Ki, std::vector<double>& c) const {
    c.assign(d0.size() + 1, 0.0);
    for (std::size_t k = 0; k < d0.size(); ++k) c[k + 1] += d0[k];
    for (std::size_t k = 0; k < n.size(); ++k) {
      c[k] += n[k] * Ki;
      c[k + 1] += n[k] * Kwp;
    }
  }
};

void check_plant(const TransferFunction& G, const char* name) {
  const std::string nm(name);
  if (G.is_discrete()) throw std::invalid_argument(nm + ": must be continuous (Ts = 0)");
  if (G.delay() != 0.0) {
    throw std::invalid_argument(nm + ": must have no dead time (the Routh region and the "
                                "polynomial norms of eq 15-34 need a rational plant; use "
                                "pade() first)");
  }
  if (!G.is_strictly_proper()) {
    throw std::invalid_argument(nm + ": must be strictly proper (003_16b843c326634719.txt "
                                "section II assumes it)");
  }
}

Problem make_problem(const TransferFunction& P, const TransferFunction& P0, double k1,
                     double k2) {
  check_plant(P, "P");
  check_plant(P0, "P0");
  if (!std::isfinite(k1) || k1 < 0.0)
    throw std::invalid_argument("k1: must be finite and >= 0, got " + num_str(k1));
  if (!std::isfinite(k2) || k2 < 0.0)
    throw std::invalid_argument("k2: must be finite and >= 0, got " + num_str(k2));
  Problem pr;
  pr.k1 = k1;
  pr.k2 = k2;
  const double lead = P.den().leading();
  pr.n = asc(P.num());
  pr.d0 = asc(P.den());
  for (auto& c : pr.n) c /= lead;
  for (auto& c : pr.d0) c /= lead;
  double nscale = 0.0;
  for (double c : pr.n) nscale = std::max(nscale, std::abs(c));
  if (std::abs(pr.n[0]) <= 1e-12 * nscale) {
    throw std::invalid_argument(
        "P: has a zero at s = 0; it cancels the integrator pole of Cu and Cw, so no PI makes "
        "the loop internally stable (003_16b843c326634719.txt section II assumes P(0) != 0)");
  }
  const double lead0 = P0.den().leading();
  pr.n0 = asc(P0.num());
  pr.d00 = asc(P0.den());
  for (auto& c : pr.n0) c /= lead0;
  for (auto& c : pr.d00) c /= lead0;
  pr.same_den = approx_equal(P.den().monic(), P0.den().monic(), 1e-12);
  if (!pr.same_den) {
    for (const auto& p : P0.poles()) {
      if (!(p.real() < 0.0)) {
        throw std::invalid_argument(
            "P0: has a pole at " + num_str(p.real()) + (p.imag() >= 0 ? "+" : "") +
            num_str(p.imag()) +
            "j in the closed right half-plane that is not a pole of P: the load response "
            "cannot be stabilized by feedback");
      }
    }
  }
  return pr;
}

/// Everything the sweep needs at one (Kwp, Ki): E2(Kup) = c0 + 2 c1 Kup + c2 Kup^2.
struct Quad {
  double c0 = kInf, c1 = 0.0, c2 = 1.0;
  double e2(double Kup) const { return c0 + 2.0 * c1 * Kup + c2 * Kup * Kup; }
  double vertex() const { return -c1 / c2; }
};

/// The E2 quadratic in Kup at (Kwp, Ki); c0 = inf when the loop is unstable.
class E2Kernel {
 public:
  explicit E2Kernel(const Problem& pr) : pr_(pr) {
    if (!pr_.same_den) {
      b_ = mul_asc(pr_.n, pr_.d00);
      for (auto& c : b_) c = -c;
      ed_ = mul_asc(pr_.n0, pr_.d0);
    } else {
      b_ = pr_.n;
      for (auto& c : b_) c = -c;
      ed_ = pr_.n0;
    }
  }
  /// E2 at (Kup, Kwp, Ki) evaluated directly as ||Eu||^2 + k1 ||Ed||^2 (no cancellation:
  /// near the stability boundary the quadratic's coefficients are huge and c0 - c1^2/c2
  /// loses every digit).  inf when unstable.
  double direct(double Kup, double Kwp, double Ki) {
    const Quad q = at(Kwp, Ki);
    if (!std::isfinite(q.c0)) return kInf;
    return value(Kup);
  }
  /// direct() at the (Kwp, Ki) of the last at() that was stable: its factorization reused.
  double value(double Kup) {
    num_ = a_;
    for (std::size_t k = 0; k < b_.size(); ++k) num_[k] += Kup * b_[k];
    const double v = ise_.inner(num_, num_) + pr_.k1 * ed_val_;
    return v >= 0.0 ? v : kInf;
  }
  /// E2 at Kup for the quadratic q of a point: from q where its terms cancel by less than
  /// 3 digits (so 1e-13 relative), else direct() (which factors that point again).
  double value_at(const Quad& q, double Kup, double Kwp, double Ki) {
    const double v = q.e2(Kup);
    return well_conditioned(q, Kup, v) ? v : direct(Kup, Kwp, Ki);
  }
  /// value_at for the q of the last at() (its factorization reused when q will not do).
  double value_here(const Quad& q, double Kup) {
    const double v = q.e2(Kup);
    return well_conditioned(q, Kup, v) ? v : value(Kup);
  }
  Quad at(double Kwp, double Ki) {
    Quad q;
    pr_.dc_into(Kwp, Ki, dc_);
    if (!routh_hurwitz(dc_.data(), static_cast<int>(dc_.size()) - 1)) return q;
    // Eu numerator: d0 + n (Kwp - Kup) = (d0 + n Kwp) + Kup (-n)   [times d00 if needed]
    a_ = pr_.d0;
    for (std::size_t k = 0; k < pr_.n.size(); ++k) a_[k] += pr_.n[k] * Kwp;
    if (pr_.same_den) {
      ise_.factor(dc_);
    } else {
      a_ = mul_asc(a_, pr_.d00);
      ise_.factor(mul_asc(dc_, pr_.d00));
    }
    if (!ise_.ok()) return q;
    ed_val_ = ise_.inner(ed_, ed_);
    q.c0 = ise_.inner(a_, a_) + pr_.k1 * ed_val_;
    q.c1 = ise_.inner(a_, b_);
    q.c2 = ise_.inner(b_, b_);
    if (!(q.c2 > 0.0) || !std::isfinite(q.c0)) q.c0 = kInf;
    return q;
  }

 private:
  static bool well_conditioned(const Quad& q, double Kup, double v) {
    const double terms = std::abs(q.c0) + 2.0 * std::abs(q.c1 * Kup) + q.c2 * Kup * Kup;
    return v > 0.0 && terms <= 1e3 * v;
  }
  const Problem& pr_;
  std::vector<double> b_, ed_, a_, num_, dc_;
  double ed_val_ = 0.0;
  IseSolver ise_;
};

/// Pass 1's evaluations on one problem's grid (see h2hinf_pi): per grid slot, the E2
/// quadratic in Kup and its minimum over the Kup grid.  They depend on P, P0, k1, the
/// resolution and the bandwidth limit, not on the alphas or k2, so a tuner's alpha and k2
/// moves reuse them (kept_grid).
struct GridEvaluations;
/// A stable grid point of pass 1: its E2 quadratic and the minimum over the Kup grid.
struct GridPoint {
  double Kwp, Ki;
  Quad q;
  double e2min;
};
/// A candidate of pass 2: Einf's lower bound, E2 and the gains.
struct GridCandidate {
  double lb, e2;
  ChoParkGains g;
};
/// The working arrays of one design, reused by the next design of the same problem: their
/// memory is allocated once.  (On the 2-core VM of docs/benchmarks.md a page of fresh memory
/// costs about 20 us to fault in, and a flood over the paper's 31 000 points touched 1400.)
struct GridScratch {
  std::vector<GridPoint> pts;
  std::vector<int> slot;
  std::vector<char> expanded;
  std::vector<std::pair<long, long>> coarse, todo;
  std::vector<double> cand_lb, cand_e2, cand_K;
  std::vector<GridCandidate> cands;
};
struct GridEvaluations {
  std::mutex mutex;         ///< held by the design that reads and fills it
  std::vector<int> index;   ///< per slot: -1 not evaluated, -2 excluded (unstable, beyond the
                            ///< limit or E2 not finite), else the index into values
  std::vector<std::pair<Quad, double>> values;  ///< the quadratic and its grid minimum
  GridScratch scratch;      ///< (not kept values: the design's working arrays)
};
/// Grids larger than this (points) are not kept (a 2e6-point index is 8 MB).
constexpr double kMaxKeptGrid = 2e6;

/// The region boxes of the last designs, by (P, max_bandwidth).
PiRegionBox kept_region_box(const TransferFunction& P, double max_bandwidth) {
  static design_detail::KeptValues<PiRegionBox> kept(4);
  return kept.get(design_detail::ExactKey().tf(P).num(max_bandwidth).str(),
                  [&] { return h2hinf_region_box(P, max_bandwidth); });
}

/// The grid evaluations of the last designs, by everything they depend on.
std::shared_ptr<GridEvaluations> kept_grid(const TransferFunction& P, const TransferFunction& P0,
                                           const H2HinfPiOptions& opt) {
  static design_detail::KeptValues<std::shared_ptr<GridEvaluations>> kept(2);
  const std::string key =
      design_detail::ExactKey().tf(P).tf(P0).num(opt.k1).num(opt.resolution).num(opt.max_bandwidth).str();
  return kept.get(key, [] { return std::make_shared<GridEvaluations>(); });
}

/// The spectral factor G = d1/dc of eq 32-34 for the problem's data.
TransferFunction spectral_factor_tf(const Problem& pr, const ChoParkGains& g) {
  const std::vector<double> du{g.Ki, g.Kup}, dw{g.Ki, g.Kwp};
  std::vector<double> u = mul_asc(pr.d0, du), w = mul_asc(pr.n0, dw), den = pr.dc(g.Kwp, g.Ki);
  if (!pr.same_den) {
    u = mul_asc(u, pr.d00);
    w = mul_asc(w, pr.d0);
    den = mul_asc(den, pr.d00);
  }
  // nu nu~ + k2^2 nw nw~ = d1 d1~ (eq 32).
  const Polynomial N = para_square(from_asc(u)) + pr.k2 * pr.k2 * para_square(from_asc(w));
  return TransferFunction(spectral_factor(N), from_asc(den));
}

NormPeak einf_peak(const Problem& pr, const ChoParkGains& g) {
  return hinfnorm_polynomial(spectral_factor_tf(pr, g));
}

double einf_exact(const Problem& pr, const ChoParkGains& g) { return einf_peak(pr, g).gain; }

/// sqrt(|Ru(jw)|^2 + k2^2 |Rw(jw)|^2) at one frequency (w = inf: |Kup|): a lower bound of Einf.
double einf_at(const Problem& pr, const ChoParkGains& g, double w) {
  if (!std::isfinite(w)) return std::abs(g.Kup);
  const cd s(0.0, w), d0 = eval_asc(pr.d0, s), dw = g.Kwp * s + g.Ki;
  const cd dc = s * d0 + eval_asc(pr.n, s) * dw;
  const cd p0d0 = eval_asc(pr.n0, s) * d0 / eval_asc(pr.d00, s);
  return std::sqrt((std::norm(d0 * (g.Kup * s + g.Ki)) + pr.k2 * pr.k2 * std::norm(p0d0 * dw)) /
                   std::norm(dc));
}

/// A value of the refinement's searches: (primary, secondary) and the primary's peak
/// frequency (Einf's; 0 when not known).
struct Eval {
  double first = kInf, second = kInf, w = 0.0;
};

/// A lower bound of Einf: |Ru|^2 + k2^2 |Rw|^2 at w = 0, w -> inf and sampled frequencies.
class EinfBound {
 public:
  EinfBound(const Problem& pr, double w_scale) {
    constexpr int K = 41;
    for (int k = 0; k < K; ++k) {
      const double w = w_scale * std::pow(10.0, -2.0 + 4.0 * k / (K - 1));
      const cd s(0.0, w);
      const cd d0 = eval_asc(pr.d0, s), n = eval_asc(pr.n, s), sd0 = s * d0;
      const cd p0d0 = eval_asc(pr.n0, s) * d0 / eval_asc(pr.d00, s);
      samples_.push_back({w, w * w, sd0.real(), sd0.imag(), n.real(), n.imag(), std::norm(d0),
                          pr.k2 * pr.k2 * std::norm(p0d0)});
    }
    // At w = 0: Ru(0) = d0(0)/n(0), Rw(0) = P0(0) d0(0)/n(0), whatever the gains; with the
    // load at the plant input P0 d0 = n0 (an integrator of P cancels: 1/(s (0.5 s + 1)) has
    // Rw(0) = 1, which P0(0) d0(0) would make 0 * inf).  Not finite: no floor (0 bounds too).
    const double ru0 = pr.d0[0] / pr.n[0];
    const double rw0 = (pr.same_den ? pr.n0[0] : pr.n0[0] / pr.d00[0] * pr.d0[0]) / pr.n[0];
    dc0_floor_ = ru0 * ru0 + pr.k2 * pr.k2 * rw0 * rw0;
    if (!std::isfinite(dc0_floor_)) dc0_floor_ = 0.0;
  }
  /// |Ru|^2 + k2^2 |Rw|^2 = (|d0|^2 |Kup s + Ki|^2 + k2^2 |P0 d0|^2 |Kwp s + Ki|^2)/|dc|^2 at
  /// every sample (dc = s d0 + n (Kwp s + Ki)): real arithmetic on the samples' constants.
  double operator()(const ChoParkGains& g) const {
    double best = std::max(dc0_floor_, g.Kup * g.Kup);
    const double ki2 = g.Ki * g.Ki, kup2 = g.Kup * g.Kup, kwp2 = g.Kwp * g.Kwp;
    for (const auto& smp : samples_) {
      const double zi = smp.w * g.Kwp;  // Kwp s + Ki = Ki + j zi
      const double dr = smp.sd0r + smp.nr * g.Ki - smp.ni * zi;
      const double di = smp.sd0i + smp.nr * zi + smp.ni * g.Ki;
      const double num = smp.ru2 * (kup2 * smp.w2 + ki2) + smp.rw2 * (ki2 + kwp2 * smp.w2);
      best = std::max(best, num / (dr * dr + di * di));
    }
    return std::sqrt(best);
  }

 private:
  struct Sample {
    double w, w2, sd0r, sd0i, nr, ni, ru2, rw2;  ///< s = jw; s d0, n; |d0|^2, k2^2 |P0 d0|^2
  };
  std::vector<Sample> samples_;
  double dc0_floor_ = 0.0;  ///< |Ru(0)|^2 + k2^2 |Rw(0)|^2, the same for every gain
};

/// The admissible Kup interval {Kup : E2(Kup) <= bound} (empty: lo > hi).
std::pair<double, double> admissible(const Quad& q, double bound) {
  const double disc = q.c1 * q.c1 - q.c2 * (q.c0 - bound);
  if (!(disc >= 0.0)) return {1.0, -1.0};
  const double r = std::sqrt(disc);
  return {(-q.c1 - r) / q.c2, (-q.c1 + r) / q.c2};
}

/// Compare (Einf, E2) lexicographically with a relative tie tolerance on Einf.
bool better(double einf, double e2, double best_einf, double best_e2) {
  const double tol = 1e-9 * std::max(1.0, std::abs(best_einf));
  if (einf < best_einf - tol) return true;
  return einf <= best_einf + tol && e2 < best_e2;
}

/// Compass (pattern) search on (Kwp, Ki) from x0 with initial step h down to h_min.
/// f returns (primary, secondary); lexicographic minimization with `better`.  At most
/// kMaxEvaluations evaluations (a guard: *exhausted is set when they ran out).
/// f(Kwp, Ki, incumbent) returns an Eval; incumbent (null at the start) is the current point's,
/// for f to cut an evaluation short when the point cannot be accepted.
template <class F>
std::array<double, 2> pattern_search(F f, std::array<double, 2> x, double h, double h_min,
                                     bool* exhausted) {
  constexpr int kMaxEvaluations = 20000;
  int evaluations = 1;
  const double h_start = h;
  Eval fx = f(x[0], x[1], nullptr);
  while (h > h_min) {
    if (evaluations > kMaxEvaluations) {
      *exhausted = true;
      break;
    }
    evaluations += 8;
    bool moved = false;
    static constexpr int dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                       {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
    for (const auto& d : dirs) {
      const std::array<double, 2> y{x[0] + h * d[0], x[1] + h * d[1]};
      const Eval fy = f(y[0], y[1], &fx);
      // `better` with the primary never rising: its tie tolerance alone is not transitive
      // (a primary creeping up within it while the secondary falls can cycle).
      if (better(fy.first, fy.second, fx.first, fx.second) && fy.first <= fx.first) {
        x = y;
        fx = fy;
        moved = true;
        break;
      }
    }
    // A success widens the step again (up to the start's): an optimum on a curved edge of
    // the admissible set is followed along it in a few steps, not in steps of h_min.
    h = moved ? std::min(2.0 * h, h_start) : 0.5 * h;
  }
  return x;
}

}  // namespace

Pid2 to_pid2(const ChoParkGains& g) {
  if (g.Kwp == 0.0) {
    throw std::invalid_argument("Kwp: is 0, so the setpoint weight b = Kup/Kwp is undefined");
  }
  return pid2(g.Kwp, g.Ki, 0.0, 0.0, g.Kup / g.Kwp, 1.0);
}

TransferFunction h2hinf_Ru(const TransferFunction& P, const ChoParkGains& g) {
  const Problem pr = make_problem(P, P, 1.0, 1.0);
  return TransferFunction(from_asc(mul_asc(pr.d0, {g.Ki, g.Kup})), from_asc(pr.dc(g.Kwp, g.Ki)));
}

TransferFunction h2hinf_Rw(const TransferFunction& P, const TransferFunction& P0,
                           const ChoParkGains& g) {
  const Problem pr = make_problem(P, P0, 1.0, 1.0);
  std::vector<double> num = mul_asc(mul_asc(pr.n0, pr.d0), {g.Ki, g.Kwp});
  std::vector<double> den = mul_asc(pr.d00, pr.dc(g.Kwp, g.Ki));
  return minreal(TransferFunction(from_asc(num), from_asc(den)));
}

double h2hinf_E2(const TransferFunction& P, const TransferFunction& P0, const ChoParkGains& g,
                 double k1) {
  const Problem pr = make_problem(P, P0, k1, 1.0);
  const std::vector<double> dc = pr.dc(g.Kwp, g.Ki);
  if (!routh_hurwitz(dc.data(), static_cast<int>(dc.size()) - 1)) {
    throw std::domain_error("gains (Kup " + num_str(g.Kup) + ", Kwp " + num_str(g.Kwp) +
                            ", Ki " + num_str(g.Ki) +
                            "): the closed loop is unstable, E2 is infinite");
  }
  // Eu = (d0 + n (Kwp - Kup))/dc, Ed = P0 d0/dc (eq 7 with unit steps).
  std::vector<double> eu = pr.d0;
  for (std::size_t k = 0; k < pr.n.size(); ++k) eu[k] += pr.n[k] * (g.Kwp - g.Kup);
  const TransferFunction Eu(from_asc(eu), from_asc(dc));
  const TransferFunction Ed(from_asc(mul_asc(pr.n0, pr.d0)), from_asc(mul_asc(pr.d00, dc)));
  const double hu = h2norm(Eu), hd = h2norm(Ed);
  return hu * hu + k1 * hd * hd;
}

TransferFunction h2hinf_spectral_factor(const TransferFunction& P, const TransferFunction& P0,
                                        const ChoParkGains& g, double k2) {
  return spectral_factor_tf(make_problem(P, P0, 1.0, k2), g);
}

double h2hinf_Einf(const TransferFunction& P, const TransferFunction& P0, const ChoParkGains& g,
                   double k2) {
  const Problem pr = make_problem(P, P0, 1.0, k2);
  if (!h2hinf_stable(P, g.Kwp, g.Ki)) {
    throw std::domain_error("gains (Kwp " + num_str(g.Kwp) + ", Ki " + num_str(g.Ki) +
                            "): the closed loop is unstable, Einf is infinite");
  }
  return einf_exact(pr, g);
}

bool h2hinf_stable(const TransferFunction& P, double Kwp, double Ki) {
  const Problem pr = make_problem(P, P, 1.0, 1.0);
  const std::vector<double> dc = pr.dc(Kwp, Ki);
  return routh_hurwitz(dc.data(), static_cast<int>(dc.size()) - 1);
}

double h2hinf_plant_frequency_scale(const TransferFunction& P) {
  double wP = 0.0;
  for (const auto& z : P.poles()) wP = std::max(wP, std::abs(z));
  for (const auto& z : P.zeros()) wP = std::max(wP, std::abs(z));
  if (wP > 0.0) return wP;
  // k/s^m: no dynamics but the integrators; the frequency where |P(jw)| = |k|/w^m = 1.
  const int m = P.den().degree() - P.num().degree();
  return std::pow(std::abs(P.num().leading() / P.den().leading()), 1.0 / std::max(1, m));
}

PiRegionBox h2hinf_region_box(const TransferFunction& P, double max_bandwidth) {
  const Problem pr = make_problem(P, P, 1.0, 1.0);
  if (!std::isfinite(max_bandwidth) || max_bandwidth < 0.0) {
    throw std::invalid_argument("max_bandwidth: must be finite and > 0 (or 0 for 4 times the "
                                "plant's fastest pole or zero), got " + num_str(max_bandwidth));
  }
  PiRegionBox box;
  const double wP = h2hinf_plant_frequency_scale(P);
  box.w_max = max_bandwidth > 0.0 ? max_bandwidth : kBandwidthFactor * wP;
  box.Kmax = 1.0 / std::abs(P(cd(0.0, box.w_max)));
  auto stable = [&](double kwp, double ki) {
    if (!(ki > 0.0)) return false;
    const std::vector<double> dc = pr.dc(kwp, ki);
    return routh_hurwitz(dc.data(), static_cast<int>(dc.size()) - 1);
  };
  // A point of the D-decomposition curve bounds the region only when gains next to it are
  // stable: the curve also has branches that bound nothing (1/(s + 1)^8 has Ki > 0 on it up
  // to Ki = 1e30 at high w, far from its region 0 < Ki < 0.31).
  // The neighbours tried include diagonal ones for the region's corners on Ki = 0 (the
  // paper's (-4, 0) and (36, 0), where it narrows to a cusp).
  auto on_boundary = [&](double kwp, double ki) {
    const double d = 1e-6 * (std::abs(kwp) + std::abs(ki) + 1e-3);
    static constexpr double dirs[8][2] = {{1, 0},  {-1, 0},  {0, 1},    {0, -1},
                                          {1, 1},  {-1, 1},  {1, 0.1},  {-1, 0.1}};
    for (const auto& u : dirs)
      if (stable(kwp + d * u[0], ki + d * u[1])) return true;
    return false;
  };
  double Kwp_min = kInf, Kwp_max = -kInf, Ki_max = 0.0;
  bool any = false, beyond = false;
  auto include = [&](double kwp, double ki, bool on_limit = false) {
    if (!on_limit && !box.within_limit(kwp, ki)) {  // a boundary of stable gains beyond it
      beyond = true;
      return;
    }
    Kwp_min = std::min(Kwp_min, kwp);
    Kwp_max = std::max(Kwp_max, kwp);
    Ki_max = std::max(Ki_max, ki);
    any = true;
  };
  // D-decomposition (eq 15): dc(jw) = 0  <=>  Kwp jw + Ki = -jw d0(jw)/n(jw): the region's
  // boundary for w > 0 (dc(0) = n(0) Ki gives the line Ki = 0).  Scanned on a log grid of 8
  // decades around the plant's and the limit's frequencies.
  const double w_top = std::max(std::max(wP, box.w_max), 1.0);
  constexpr int K = 20001;
  double prev_ki = 0.0, prev_kwp = 0.0;
  bool have_prev = false;
  for (int k = 0; k < K; ++k) {
    const double w = 1e-4 * w_top * std::pow(1e8, static_cast<double>(k) / (K - 1));
    const cd s(0.0, w);
    const cd v = -s * eval_asc(pr.d0, s) / eval_asc(pr.n, s);
    const double ki = v.real(), kwp = v.imag() / w;
    if (!std::isfinite(ki) || !std::isfinite(kwp)) continue;
    if (ki >= 0.0 && on_boundary(kwp, ki)) include(kwp, ki);
    // Where the curve crosses Ki = 0, the crossing itself (linear interpolation).
    if (have_prev && (ki >= 0.0) != (prev_ki >= 0.0)) {
      const double t = prev_ki / (prev_ki - ki);
      const double kc = prev_kwp + t * (kwp - prev_kwp);
      if (on_boundary(kc, 0.0)) include(kc, 0.0);
    }
    prev_ki = ki;
    prev_kwp = kwp;
    have_prev = true;
  }
  // The w -> 0 end of the curve: Kwp -> -d0(0)/n(0) (the line Ki = 0 meets it there).
  const double kwp0 = -pr.d0[0] / pr.n[0];
  if (on_boundary(kwp0, 0.0)) include(kwp0, 0.0);
  // The limit's own edge, Kwp = Kmax cos t, Ki = w_max Kmax sin t: where it has stable gains,
  // it bounds the part of the region that is searched, and the limit cuts the region.
  constexpr int M = 2001;
  for (int k = 1; k < M - 1; ++k) {
    const double t = kPi * static_cast<double>(k) / (M - 1);
    const double kwp = box.Kmax * std::cos(t), ki = box.w_max * box.Kmax * std::sin(t);
    if (stable(kwp, ki)) {  // (its ends at Ki -> 0, t -> 0 and pi: the nearest samples)
      box.limited = true;
      include(kwp, ki, true);
    }
  }
  if (!any) {
    if (beyond) {
      throw std::invalid_argument(
          "max_bandwidth: no stabilizing PI has its loop gain |P (Kwp + Ki/s)| <= 1 at w_max = " +
          num_str(box.w_max) + " rad/s (the plant needs a faster loop): raise max_bandwidth");
    }
    throw std::invalid_argument(
        "P: no PI gains (Kwp, Ki) stabilize the loop: the Routh-Hurwitz region is empty");
  }
  box.Kwp_min = Kwp_min;
  box.Kwp_max = Kwp_max;
  box.Ki_max = Ki_max;
  if (!(box.Ki_max > 0.0) || !(box.Kwp_max > box.Kwp_min)) {
    throw std::invalid_argument(
        "P: no PI gains (Kwp, Ki) stabilize the loop: the Routh-Hurwitz region is empty");
  }
  return box;
}

H2HinfPiResult h2hinf_pi(const TransferFunction& P, const TransferFunction& P0,
                         const H2HinfPiOptions& opt) {
  const Problem pr = make_problem(P, P0, opt.k1, opt.k2);
  if (opt.alphas.empty()) throw std::invalid_argument("alphas: must not be empty");
  for (double a : opt.alphas) {
    if (!std::isfinite(a) || a < 0.0)
      throw std::invalid_argument("alphas: every alpha must be finite and >= 0, got " +
                                  num_str(a));
  }
  if (!std::isfinite(opt.resolution) || !(opt.resolution > 0.0)) {
    throw std::invalid_argument("resolution: must be positive, got " + num_str(opt.resolution));
  }
  H2HinfPiResult res;
  res.region = opt.keep_grid ? kept_region_box(P, opt.max_bandwidth) : h2hinf_region_box(P, opt.max_bandwidth);
  const PiRegionBox& box = res.region;
  // The searched gains: stabilizing (E2Kernel::at) and within the bandwidth limit.
  auto searched = [&](double Kwp, double Ki) { return Ki > 0.0 && box.within_limit(Kwp, Ki); };
  if (box.limited) {
    res.warnings.push_back(
        "h2hinf-pi: the stabilizing gains reach beyond the bandwidth limit (E2 keeps falling "
        "towards faster loops), so the search covers only loops with gain |P (Kwp + Ki/s)| <= 1 "
        "at w_max = " + num_str(box.w_max) + " rad/s (" +
        (opt.max_bandwidth > 0.0 ? std::string("max_bandwidth")
                                 : "4 times the plant's fastest pole or zero; max_bandwidth "
                                   "sets it") +
        "): " + num_str(box.Kwp_min) + " < Kwp < " +
        num_str(box.Kwp_max) + ", 0 < Ki < " + num_str(box.Ki_max));
  }
  const double h = opt.resolution;
  const long i_lo = static_cast<long>(std::floor(res.region.Kwp_min / h)) + 1;
  const long i_hi = static_cast<long>(std::ceil(res.region.Kwp_max / h)) - 1;
  const long j_hi = static_cast<long>(std::ceil(res.region.Ki_max / h));
  const double npts = static_cast<double>(i_hi - i_lo + 1) * static_cast<double>(j_hi);
  if (npts > 1e7) {
    throw std::invalid_argument("resolution: " + num_str(h) + " gives " + num_str(npts) +
                                " grid points over the stability region (limit 1e7)");
  }
  if (box.Kwp_max - box.Kwp_min < 10.0 * h || box.Ki_max < 10.0 * h) {
    res.warnings.push_back(
        "h2hinf-pi: the stability region spans only " + num_str(box.Kwp_min) + " < Kwp < " +
        num_str(box.Kwp_max) + ", 0 < Ki < " + num_str(box.Ki_max) +
        ", fewer than 10 steps of the grid (resolution " + num_str(h) +
        ") in one of them: a finer resolution resolves it better");
  }
  auto report = [&](double f) {
    if (opt.progress) opt.progress(std::clamp(f, 0.0, 1.0));
  };

  // Pass 1: the E2 quadratic in Kup at the stable grid points (Kwp, Ki) that matter.  Only
  // the points with min E2 <= min E2 + max alpha can enter a row (pass 2), so the grid is
  // visited coarse to fine: every c-th point in both directions (c so that about 1000 are),
  // a descent on the grid from the coarse minimum to the grid's minimum, then a flood fill of
  // the grid points whose E2 is within max alpha of it, from every coarse point that is.  It
  // finds every such point connected to a coarse one (the sublevel sets of E2 are one valley
  // around its minimum: the exhaustive scan of the paper's 64000-point box gave the same rows
  // in Tables 1 and 2), at a fraction of the box's points.
  // The evaluations of the points: kept from earlier designs of the same problem (a tuner's
  // alpha moves), or this design's own.  Either way the same numbers, visited in the same
  // order: only the computing of a point already computed is skipped.
  const std::size_t nslots = static_cast<std::size_t>(std::max(0.0, npts));
  const bool keeping = opt.keep_grid && npts <= kMaxKeptGrid;
  const std::shared_ptr<GridEvaluations> grid = keeping ? kept_grid(P, P0, opt) : std::make_shared<GridEvaluations>();
  const std::lock_guard<std::mutex> grid_lock(grid->mutex);
  if (keeping && grid->index.size() != nslots) grid->index.assign(nslots, -1);
  GridScratch& work = grid->scratch;
  std::vector<GridPoint>& pts = work.pts;
  pts.clear();
  pts.reserve(nslots);  // (only the used part is touched)
  E2Kernel e2k(pr);
  const long width = i_hi - i_lo + 1;
  // slot[(i - i_lo) + width (j - 1)]: -1 not visited, -2 unstable or beyond the limit, else
  // the index into pts.
  std::vector<int>& slot = work.slot;
  slot.assign(nslots, -1);
  auto visit = [&](long i, long j) -> int {
    if (i < i_lo || i > i_hi || j < 1 || j > j_hi) return -2;
    const std::size_t at = static_cast<std::size_t>((i - i_lo) + width * (j - 1));
    int& sl = slot[at];
    if (sl != -1) return sl;
    sl = -2;
    const double Kwp = static_cast<double>(i) * h, Ki = static_cast<double>(j) * h;
    int* ev = keeping ? &grid->index[at] : nullptr;  // null: nothing kept
    std::pair<Quad, double> value;
    if (!ev || *ev == -1) {
      ++res.evaluated_grid_points;
      if (ev) *ev = -2;
      if (!searched(Kwp, Ki)) return sl;
      value.first = e2k.at(Kwp, Ki);
      if (!std::isfinite(value.first.c0)) return sl;
      value.second = e2k.value_here(value.first, std::round(value.first.vertex() / h) * h);
      if (!std::isfinite(value.second)) return sl;
      if (ev) {
        grid->values.push_back(value);
        *ev = static_cast<int>(grid->values.size()) - 1;
      }
    } else if (*ev < 0) {
      return sl;
    } else {
      value = grid->values[static_cast<std::size_t>(*ev)];
    }
    pts.push_back({Kwp, Ki, value.first, value.second});
    sl = static_cast<int>(pts.size()) - 1;
    return sl;
  };
  static constexpr long kNeighbours[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                             {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  const long c = std::max(1L, static_cast<long>(std::ceil(std::sqrt(std::max(0.0, npts) / 1000.0))));
  std::vector<std::pair<long, long>>& coarse = work.coarse;
  coarse.clear();
  for (long i = i_lo; i <= i_hi; i += c)
    for (long j = 1; j <= j_hi; j += c)
      if (visit(i, j) >= 0) coarse.push_back({i, j});
  report(0.1);
  auto grid_of = [&](const GridPoint& p) {
    return std::pair<long, long>{std::lround(p.Kwp / h), std::lround(p.Ki / h)};
  };
  std::size_t best_idx = 0;
  double best_e2 = kInf;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (pts[k].e2min < best_e2) best_e2 = pts[k].e2min, best_idx = k;
  if (!pts.empty()) {  // descent to the grid minimum (steepest of the 8 neighbours)
    for (bool moved = true; moved;) {
      moved = false;
      const auto [i0, j0] = grid_of(pts[best_idx]);
      std::size_t next = best_idx;
      for (const auto& d : kNeighbours) {
        const int k = visit(i0 + d[0], j0 + d[1]);
        if (k >= 0 && pts[static_cast<std::size_t>(k)].e2min < pts[next].e2min)
          next = static_cast<std::size_t>(k);
      }
      if (next != best_idx) best_idx = next, moved = true;
    }
    best_e2 = pts[best_idx].e2min;
    double alpha_max = 0.0;
    for (double a : opt.alphas) alpha_max = std::max(alpha_max, a);
    auto within = [&](double e2) {
      return e2 <= best_e2 + alpha_max + 1e-12 * std::max(1.0, best_e2);
    };
    std::vector<std::pair<long, long>>& todo = work.todo;
    todo.clear();
    for (const auto& ij : coarse)
      if (within(pts[static_cast<std::size_t>(visit(ij.first, ij.second))].e2min)) todo.push_back(ij);
    todo.push_back(grid_of(pts[best_idx]));
    std::vector<char>& expanded = work.expanded;
    expanded.assign(slot.size(), 0);
    while (!todo.empty()) {
      const auto [i0, j0] = todo.back();
      todo.pop_back();
      char& ex = expanded[static_cast<std::size_t>((i0 - i_lo) + width * (j0 - 1))];
      if (ex) continue;
      ex = 1;
      for (const auto& d : kNeighbours) {
        const int k = visit(i0 + d[0], j0 + d[1]);
        if (k < 0) continue;
        const GridPoint& p = pts[static_cast<std::size_t>(k)];
        if (p.e2min < best_e2) best_e2 = p.e2min, best_idx = static_cast<std::size_t>(k);
        if (within(p.e2min)) todo.push_back({i0 + d[0], j0 + d[1]});
      }
    }
  }
  report(0.5);
  if (pts.empty()) {  // the region is not empty (h2hinf_region_box), but thin or cut off
    throw std::invalid_argument(
        std::string(box.limited ? "max_bandwidth" : "resolution") + ": no grid point (Kwp, Ki) "
        "of step " + num_str(h) + " stabilizes the loop" +
        (box.limited ? " within the bandwidth limit w_max = " + num_str(box.w_max) +
                           " rad/s: the stabilizing gains lie beyond it; raise max_bandwidth "
                           "(or refine the resolution)"
                     : ": the stability region is thinner than the grid step; refine the "
                       "resolution"));
  }
  res.E2_min_grid = best_e2;

  // A frequency scale for the bound samples: the largest root magnitude of P and the
  // crossing frequency of the region boundary.
  double wscale = 1.0;
  for (const auto& z : P.poles()) wscale = std::max(wscale, std::abs(z));
  const EinfBound lower(pr, wscale);

  // Pass 2: per alpha, the Kup nearest 0 of the admissible grid interval at every point, and
  // Einf's lower bound there; Einf exactly only where that bound can beat the best so far,
  // in increasing order of it.  The candidate of the lowest bound gives the first best: only
  // the candidates whose bound is below its Einf are kept and sorted.
  std::vector<double>&cand_lb = work.cand_lb, &cand_e2 = work.cand_e2, &cand_K = work.cand_K;
  cand_lb.assign(pts.size(), 0.0);
  cand_e2.assign(pts.size(), 0.0);
  cand_K.assign(pts.size(), 0.0);
  std::vector<GridCandidate>& cands = work.cands;
  for (std::size_t ia = 0; ia < opt.alphas.size(); ++ia) {
    const double alpha = opt.alphas[ia];
    const double bound = best_e2 + alpha + 1e-12 * std::max(1.0, best_e2);
    std::size_t first = pts.size();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const GridPoint& p = pts[k];
      cand_lb[k] = kInf;
      if (p.e2min > bound) continue;
      const auto [lo, hi] = admissible(p.q, bound);
      double K;
      if (lo <= 0.0 && hi >= 0.0) {
        K = 0.0;
      } else if (lo > 0.0) {
        K = std::ceil(lo / h - 1e-9) * h;
      } else {
        K = std::floor(hi / h + 1e-9) * h;
      }
      double e2 = e2k.value_at(p.q, K, p.Kwp, p.Ki);
      if (e2 > bound) {  // rounding at the interval's end: fall back to the grid minimum
        K = std::round(p.q.vertex() / h) * h;
        e2 = p.e2min;
      }
      if (!(e2 <= bound)) continue;
      cand_lb[k] = lower({K, p.Kwp, p.Ki});
      cand_e2[k] = e2;
      cand_K[k] = K;
      if (first == pts.size() || cand_lb[k] < cand_lb[first]) first = k;
    }
    cands.clear();
    if (first < pts.size()) {
      const double e0 = einf_exact(pr, {cand_K[first], pts[first].Kwp, pts[first].Ki});
      const double keep = e0 + 1e-9 * std::max(1.0, e0);
      for (std::size_t k = 0; k < pts.size(); ++k)
        if (cand_lb[k] <= keep) cands.push_back({cand_lb[k], cand_e2[k], {cand_K[k], pts[k].Kwp, pts[k].Ki}});
    }
    std::sort(cands.begin(), cands.end(),
              [](const GridCandidate& a, const GridCandidate& b) { return a.lb < b.lb; });
    TradeoffRow row;
    row.alpha = alpha;
    row.Einf = kInf;
    row.E2 = kInf;
    for (const GridCandidate& c : cands) {
      const double tol = 1e-9 * std::max(1.0, row.Einf);
      if (c.lb > row.Einf + tol) break;
      if (c.lb >= row.Einf - tol && c.e2 >= row.E2) continue;
      const double ei = einf_exact(pr, c.g);
      if (better(ei, c.e2, row.Einf, row.E2)) {
        row.Einf = ei;
        row.E2 = c.e2;
        row.gains = c.g;
      }
    }
    res.grid.push_back(row);
    report(0.5 + 0.3 * static_cast<double>(ia + 1) / static_cast<double>(opt.alphas.size()));
  }

  // Refinement off the grid: the exact minimum of E2, then of Einf per alpha.
  if (opt.refine) {
    E2Kernel ek(pr);
    // The searches run on the plane, each point taken radially onto the bandwidth limit's
    // ellipse when beyond it: an optimum on the limit is then approached along a continuous
    // function, where a wall (infinity beyond the limit) would make the compass search creep
    // along the curved edge in steps of 1e-7.
    auto onto_limit = [&](std::array<double, 2> x) {
      const double r = std::hypot(x[0], x[1] / box.w_max) / box.Kmax;
      if (r > 1.0) x = {x[0] * (1.0 - 1e-12) / r, x[1] * (1.0 - 1e-12) / r};
      return x;
    };
    bool exhausted = false;
    auto e2_at = [&](double kwp, double ki, const Eval*) -> Eval {
      const auto [Kwp, Ki] = onto_limit({kwp, ki});
      if (!searched(Kwp, Ki)) return {};
      const Quad q = ek.at(Kwp, Ki);
      if (!std::isfinite(q.c0)) return {};
      return {ek.value(q.vertex()), 0.0};
    };
    const GridPoint& p0 = pts[best_idx];
    const auto xm = onto_limit(pattern_search(e2_at, {p0.Kwp, p0.Ki}, h, 1e-7, &exhausted));
    const Quad qm = ek.at(xm[0], xm[1]);
    res.E2_min_exact = ek.value(qm.vertex());
    for (std::size_t ia = 0; ia < res.grid.size(); ++ia) {
      const double alpha = res.grid[ia].alpha;
      const double bound = res.E2_min_exact + alpha;
      auto kup_for = [&](const Quad& q) -> double {
        const auto [lo, hi] = admissible(q, bound);
        if (lo > hi) return std::numeric_limits<double>::quiet_NaN();
        if (lo <= 0.0 && hi >= 0.0) return 0.0;
        return lo > 0.0 ? lo : hi;
      };
      // A step is accepted only if its Einf does not exceed the current point's (see
      // pattern_search), so where the gain at the current point's peak frequency already
      // does (a lower bound of Einf), that bound stands in for the exact norm: the search
      // takes the same path with most of its norms skipped.
      auto f = [&](double kwp, double ki, const Eval* incumbent) -> Eval {
        const auto [Kwp, Ki] = onto_limit({kwp, ki});
        if (!searched(Kwp, Ki)) return {};
        const Quad q = ek.at(Kwp, Ki);
        if (!std::isfinite(q.c0)) return {};
        const double K = kup_for(q);
        if (!std::isfinite(K)) return {};
        const double e2 = ek.value(K);
        if (!(e2 <= bound * (1.0 + 1e-9))) return {};
        if (incumbent && std::isfinite(incumbent->first) && incumbent->w > 0.0) {
          const double lb = einf_at(pr, {K, Kwp, Ki}, incumbent->w);
          if (lb > incumbent->first) return {lb, e2, 0.0};
        }
        const NormPeak np = einf_peak(pr, {K, Kwp, Ki});
        return {np.gain, e2, np.frequency};
      };
      TradeoffRow row;
      row.alpha = alpha;
      std::array<double, 2> x{xm[0], xm[1]};
      if (alpha > 0.0) {
        // Start from the better of the grid row and the E2 minimizer.
        const Eval fg = f(res.grid[ia].gains.Kwp, res.grid[ia].gains.Ki, nullptr);
        const Eval fm = f(xm[0], xm[1], nullptr);
        if (better(fg.first, fg.second, fm.first, fm.second))
          x = {res.grid[ia].gains.Kwp, res.grid[ia].gains.Ki};
        x = onto_limit(pattern_search(f, x, h, 1e-6, &exhausted));
      }
      const Quad q = ek.at(x[0], x[1]);
      const double K = alpha > 0.0 ? kup_for(q) : q.vertex();
      row.gains = {K, x[0], x[1]};
      row.E2 = ek.direct(K, x[0], x[1]);
      row.Einf = einf_exact(pr, row.gains);
      res.exact.push_back(row);
      report(0.8 + 0.2 * static_cast<double>(ia + 1) / static_cast<double>(res.grid.size()));
    }
    if (exhausted) {
      res.warnings.push_back("h2hinf-pi: the refinement off the grid stopped at its evaluation "
                             "limit before reaching a step of 1e-6: the exact rows may be off "
                             "by more than that");
    }
  } else {
    res.E2_min_exact = res.E2_min_grid;
  }

  // The knee: farthest from the chord between the first and last rows (normalized).
  const auto& rows = res.grid;
  if (rows.size() >= 3) {
    double e2lo = kInf, e2hi = -kInf, eilo = kInf, eihi = -kInf;
    for (const auto& r : rows) {
      e2lo = std::min(e2lo, r.E2);
      e2hi = std::max(e2hi, r.E2);
      eilo = std::min(eilo, r.Einf);
      eihi = std::max(eihi, r.Einf);
    }
    const double sx = e2hi > e2lo ? e2hi - e2lo : 1.0, sy = eihi > eilo ? eihi - eilo : 1.0;
    auto X = [&](const TradeoffRow& r) { return (r.E2 - e2lo) / sx; };
    auto Y = [&](const TradeoffRow& r) { return (r.Einf - eilo) / sy; };
    const double x0 = X(rows.front()), y0 = Y(rows.front());
    const double dx = X(rows.back()) - x0, dy = Y(rows.back()) - y0;
    const double len = std::hypot(dx, dy);
    double dmax = -1.0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double d = len > 0.0 ? std::abs(dx * (Y(rows[k]) - y0) - dy * (X(rows[k]) - x0)) / len
                                 : 0.0;
      if (d > dmax) {
        dmax = d;
        res.knee = k;
      }
    }
  }
  res.chosen = (opt.refine ? res.exact : res.grid)[res.knee].gains;
  if (res.chosen.Kwp == 0.0) {
    res.warnings.push_back("the knee has Kwp = 0: the setpoint weight b is undefined; the "
                           "grid row is reported instead");
    res.chosen = res.grid[res.knee].gains;
  }
  res.controller = to_pid2(res.chosen);
  report(1.0);
  return res;
}

}  // namespace twodof
