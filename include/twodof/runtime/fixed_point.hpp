#pragma once
// twodof/runtime/fixed_point.hpp -- saturating Q31 fixed point for the runtime (C++17, no heap,
// no exceptions).
//
// Conventions (docs/runtime.md, "Q31 scaling rules"):
//  * Q31 holds x = raw / 2^31 in [-1, 1 - 2^-31].  Signals are scaled by a user full scale
//    (Pid2Params::y_full_scale for r and y, u_full_scale for u) so that |x| < 1.
//  * Every operation saturates to [INT32_MIN, INT32_MAX]; nothing wraps.  Negation of
//    INT32_MIN gives INT32_MAX.
//  * Q31 * Q31 rounds half up: (a b + 2^30) >> 31 (arithmetic shift).
//  * A gain g (any real with |g| < 2^30) is a Q31Gain: mantissa m in (-2^31, 2^31) and shift s
//    in [-31, 30] with g ~= m 2^(s - 31); g * x = (m x + 2^(30 - s)) >> (31 - s), saturated.
//    The mantissa is normalised to |m| >= 2^30 whenever s > -31, so every gain keeps 31
//    significant bits whatever its magnitude.
//  * Conversion from double rounds to nearest and saturates; NaN converts to 0.
// The generated C of codegen/ repeats exactly these operations (bit-identical outputs).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "twodof/runtime/status.hpp"

// Branch hint for the per-sample guards (C++17 has no [[unlikely]]): the fault path is laid
// out of line, so the normal path of compute() falls through without a taken jump.  NOINLINE
// keeps a rarely taken general path out of a hot inline function.
#if defined(__GNUC__) || defined(__clang__)
#define TWODOF_RUNTIME_UNLIKELY(x) __builtin_expect(!!(x), 0)
#define TWODOF_RUNTIME_NOINLINE __attribute__((noinline))
#define TWODOF_RUNTIME_COLD __attribute__((noinline, cold))
// A compiler barrier on a rare path: the values it reads come from memory there, so that the
// normal path need not keep them in registers for it.
#define TWODOF_RUNTIME_RELOAD() __asm__ volatile("" ::: "memory")
#else
#define TWODOF_RUNTIME_UNLIKELY(x) (x)
#define TWODOF_RUNTIME_NOINLINE
#define TWODOF_RUNTIME_COLD
#define TWODOF_RUNTIME_RELOAD()
#endif

namespace twodof::runtime {

/// Finiteness by one subtraction: x - x is exactly 0 for every finite x and NaN for +-Inf and
/// NaN, and NaN is the only value unequal to itself.  The same answer as std::isfinite (both
/// rely on IEEE semantics; -ffinite-math-only breaks either), without the two constants (the
/// |x| mask and the largest finite value) std::isfinite loads: on x86-64 a copy, a subtraction,
/// a compare and a branch.
template <class F>
constexpr bool finite_by_subtraction(F x) {
  const F d = x - x;
  return d == d;
}

/// x, or 0 when |x| is below the smallest normal number.  A decaying state (a filter memory,
/// an RST partial sum) otherwise ends in the subnormal range and may stay there (round to
/// nearest keeps a x for the smallest subnormals when a > 1/2): each later operation on it is
/// slow on x86 (microcode assists) and gives other values on a flush-to-zero target.  The
/// states are flushed where they are stored, so a state never holds a subnormal: on a target
/// that flushes results to zero, the same step flushes the same value.
template <class F>
inline F flush_subnormal(F x) {
  return std::fabs(x) < std::numeric_limits<F>::min() ? F(0) : x;
}

struct Q31 {
  std::int32_t raw = 0;  ///< the value times 2^31

  static constexpr Q31 from_raw(std::int32_t r) { Q31 q; q.raw = r; return q; }
  /// Saturating conversion: std::int64_t range first, then INT32.
  static constexpr Q31 saturate(std::int64_t v) {
    return from_raw(v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(v)));
  }
  /// Round to nearest; saturate outside [-1, 1); NaN gives 0.
  static Q31 from_double(double x) {
    if (!(x == x)) return from_raw(0);
    const double s = x * 2147483648.0;
    if (s >= 2147483647.0) return from_raw(INT32_MAX);
    if (s <= -2147483648.0) return from_raw(INT32_MIN);
    return from_raw(static_cast<std::int32_t>(std::llround(s)));
  }
  constexpr double to_double() const { return static_cast<double>(raw) / 2147483648.0; }

  friend constexpr Q31 operator+(Q31 a, Q31 b) { return saturate(std::int64_t{a.raw} + b.raw); }
  friend constexpr Q31 operator-(Q31 a, Q31 b) { return saturate(std::int64_t{a.raw} - b.raw); }
  friend constexpr Q31 operator-(Q31 a) { return saturate(-std::int64_t{a.raw}); }
  friend constexpr Q31 operator*(Q31 a, Q31 b) {
    return saturate((std::int64_t{a.raw} * b.raw + (std::int64_t{1} << 30)) >> 31);
  }
  friend constexpr bool operator<(Q31 a, Q31 b) { return a.raw < b.raw; }
  friend constexpr bool operator>(Q31 a, Q31 b) { return a.raw > b.raw; }
  friend constexpr bool operator<=(Q31 a, Q31 b) { return a.raw <= b.raw; }
  friend constexpr bool operator>=(Q31 a, Q31 b) { return a.raw >= b.raw; }
  friend constexpr bool operator==(Q31 a, Q31 b) { return a.raw == b.raw; }
  friend constexpr bool operator!=(Q31 a, Q31 b) { return a.raw != b.raw; }
};

/// A real gain as mantissa and shift (see the header comment).
struct Q31Gain {
  std::int32_t mant = 0;  ///< signed mantissa, |mant| < 2^31
  std::int32_t shift = 0; ///< binary exponent, in [-31, 30]

  /// Nearest representable gain; ok is false when |g| >= 2^30 or g is not finite.
  static Q31Gain from_double(double g, bool& ok) {
    Q31Gain k;
    ok = std::isfinite(g);
    if (!ok || g == 0.0) return k;
    int e = 0;
    std::frexp(g, &e);        // g = f 2^e, 0.5 <= |f| < 1
    if (e > 30) { ok = false; return k; }
    if (e < -31) e = -31;  // very small gains lose significant bits, never range
    long long m = std::llround(std::ldexp(g, 31 - e));
    if (m == (1LL << 31) || m == -(1LL << 31)) {  // rounding reached 1: renormalise
      if (e == 30) { ok = false; return k; }
      ++e;
      m = std::llround(std::ldexp(g, 31 - e));
    }
    k.mant = static_cast<std::int32_t>(m);
    k.shift = e;
    return k;
  }
  double to_double() const { return std::ldexp(static_cast<double>(mant), shift - 31); }

  friend constexpr Q31 operator*(Q31Gain g, Q31 x) {
    const int sh = 31 - g.shift;  // in [1, 62]
    return Q31::saturate((std::int64_t{g.mant} * x.raw + (std::int64_t{1} << (sh - 1))) >> sh);
  }
};

/// Per-type arithmetic the generic controllers need: the gain type, conversions from the
/// double-valued parameters, and the finiteness test of the NaN/Inf guard.
template <class T>
struct scalar_traits {
  static_assert(sizeof(T) == 0, "twodof::runtime supports double, float and Q31");
};
template <>
struct scalar_traits<double> {
  using gain = double;
  static constexpr bool is_fixed = false;
  static double from_double(double x) { return x; }
  static gain gain_from_double(double g, bool& ok) { ok = std::isfinite(g); return g; }
  static double to_double(double x) { return x; }
  static double gain_to_double(gain g) { return g; }
  static bool is_finite(double x) { return finite_by_subtraction(x); }
  /// |x| in [smallest normal, largest finite]: false for 0, subnormals, +-Inf and NaN (as
  /// std::isnormal).  The one test on the normal path of a controller's compute(): its rare
  /// other side tells a fault (not finite) from a value to flush (below the normal range).
  static bool is_normal(double x) {
    // the exponent field in [1, 2046]: from the high word doubled (sign dropped), one unsigned
    // compare (a lea and a cmp on x86-64)
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    const std::uint32_t hi = static_cast<std::uint32_t>(b >> 32);
    return hi * 2u - 0x00200000u < 0xffc00000u;
  }
  /// The full range: infinities for floating point (limits then never bind).
  static double lowest() { return -HUGE_VAL; }
  static double highest() { return HUGE_VAL; }
  static constexpr gain unit_gain() { return 1.0; }
  static constexpr double nan() { return std::numeric_limits<double>::quiet_NaN(); }
  static bool gain_ok(gain g) { return finite_by_subtraction(g); }
  /// A state below the smallest normal magnitude becomes 0 (see flush_subnormal()).
  static double flush(double x) { return flush_subnormal(x); }
};
template <>
struct scalar_traits<float> {
  using gain = float;
  static constexpr bool is_fixed = false;
  static float from_double(double x) { return static_cast<float>(x); }
  static gain gain_from_double(double g, bool& ok) {
    const float f = static_cast<float>(g);
    ok = std::isfinite(f);
    return f;
  }
  static double to_double(float x) { return x; }
  static double gain_to_double(gain g) { return g; }
  static bool is_finite(float x) { return finite_by_subtraction(x); }
  static bool is_normal(float x) {
    std::uint32_t b;  // the exponent field in [1, 254], as for double
    std::memcpy(&b, &x, sizeof b);
    return b * 2u - 0x01000000u < 0xfe000000u;
  }
  static float lowest() { return -HUGE_VALF; }
  static float highest() { return HUGE_VALF; }
  static constexpr gain unit_gain() { return 1.0f; }
  static constexpr float nan() { return std::numeric_limits<float>::quiet_NaN(); }
  static bool gain_ok(gain g) { return finite_by_subtraction(g); }
  static float flush(float x) { return flush_subnormal(x); }
};
template <>
struct scalar_traits<Q31> {
  using gain = Q31Gain;
  static constexpr bool is_fixed = true;
  static Q31 from_double(double x) { return Q31::from_double(x); }
  static gain gain_from_double(double g, bool& ok) { return Q31Gain::from_double(g, ok); }
  static double to_double(Q31 x) { return x.to_double(); }
  static double gain_to_double(gain g) { return g.to_double(); }
  /// Every Q31 value is finite (saturation replaces overflow).
  static constexpr bool is_finite(Q31) { return true; }
  static constexpr bool is_normal(Q31) { return true; }
  static constexpr Q31 lowest() { return Q31::from_raw(INT32_MIN); }
  static constexpr Q31 highest() { return Q31::from_raw(INT32_MAX); }
  /// 1.0 as mantissa 2^30 and shift 1 (what Q31Gain::from_double(1.0) gives).
  static constexpr gain unit_gain() { return Q31Gain{1 << 30, 1}; }
  /// A Q31 gain is usable when its shift is in [-31, 30] (a right shift of 1..62).
  static constexpr bool gain_ok(gain g) { return g.shift >= -31 && g.shift <= 30; }
  /// Fixed point has no subnormals.
  static constexpr Q31 flush(Q31 x) { return x; }
};

/// Q31: a finite output limit beyond the output full scale, |u_max| > u_full_scale, would be
/// clipped to the full scale silently (issue 15 sec. 3): refused, naming the limit.  An
/// infinite limit means none (the full scale then bounds the output).  Double and float work in
/// physical units and have no such constraint.
template <class T>
Status limits_within_full_scale(double u_min, double u_max, double u_full_scale) {
  if constexpr (scalar_traits<T>::is_fixed) {
    if (std::isfinite(u_max) && std::fabs(u_max) > u_full_scale)
      return invalid("u_max", "beyond u_full_scale: Q31 would clip the limit to the full scale (raise u_full_scale)");
    if (std::isfinite(u_min) && std::fabs(u_min) > u_full_scale)
      return invalid("u_min", "beyond u_full_scale: Q31 would clip the limit to the full scale (raise u_full_scale)");
  }
  return Status{};
}

/// Clamp x into [lo, hi] (lo <= hi), written as max then min so that it compiles to
/// maxsd/minsd; a NaN x gives lo (the controllers test finiteness before clamping).
template <class T>
constexpr T clamp(T x, T lo, T hi) {
  const T a = lo < x ? x : lo;
  return a < hi ? a : hi;
}

/// The output limits in T's units, u / us (us: the Q31 full scale, 1 for double and float).
/// A finite limit beyond T's range (float: 3.4e38) would become +-inf and pin the output
/// there, and two limits that round to one value leave no range (u_min = 1.79768e308,
/// u_max = 1.79769e308 are both +inf in float): both are refused, naming the limit
/// (fuzz_runtime findings, tests/runtime/test_fuzz_findings.cpp).
template <class T>
Status scalar_limits(double u_min, double u_max, double us, T& lo, T& hi) {
  using tr = scalar_traits<T>;
  lo = tr::from_double(u_min / us);
  hi = tr::from_double(u_max / us);
  if (std::isfinite(u_min) && !tr::is_finite(lo)) return invalid("u_min", "out of the scalar type's range");
  if (std::isfinite(u_max) && !tr::is_finite(hi)) return invalid("u_max", "out of the scalar type's range");
  if (!(lo < hi)) return invalid("u_max", "must be greater than u_min in the scalar type (they round to one value)");
  return Status{};
}

}  // namespace twodof::runtime
