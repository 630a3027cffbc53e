#pragma once
// twodof/codegen/c_codegen.hpp -- C99 for a designed controller, matching runtime/ sample for
// sample (double and float: the same operations in the same order, so identical results on an
// IEEE target without FMA contraction; Q31: the same saturating integer operations, so
// bit-identical results).
//
// Generated API (TI DCL's shape), for a prefix NAME and T = double, float or int32_t holding
// Q31; each function is the runtime's member of the same name:
//   typedef struct { ... } NAME_state;                 states, no heap
//   void NAME_init(NAME_state* s);                      construct + reset() (bumpless start)
//   T    NAME_compute(NAME_state* s, T r, T y);         compute(r, y)
//   void NAME_update(NAME_state* s, T u_applied);       update(u_applied)
//   int  NAME_fault(const NAME_state* s);               fault()
// Pid2 also (the coefficients NAME_coeffs live in the state; NAME_COEFFS are the design's):
//   void NAME_reset(s, u0), NAME_reset_to(s, u0, r0, y0)     reset(u0), reset(u0, r0, y0)
//   int  NAME_retune(s, const NAME_coeffs* k)                retune(k), bumpless (0 / -1)
//   int  NAME_set_limits(s, u_min, u_max)                    set_limits(), bumpless (0 / -1)
//   void NAME_set_manual(s, u), NAME_set_auto(s); int NAME_manual(s)    the mode
// Rst also: NAME_reset(s), NAME_retune(s, k, u_applied) (= stage(k) + apply_staged(u_applied)),
// NAME_set_limits(s, u_min, u_max).  Switching PI also: int NAME_band(s) (gamma()), NAME_reset(s),
// NAME_reset_to(s, u0, r0, y0), NAME_retune(s, k) (bumpless, as Pid2's), NAME_set_limits.
// Controllers: Pid2 (runtime::Pid2), RST of any order up to 16 (runtime::Rst), the switching
// PI of 004 (runtime::SwitchingPi, both band-switch rules) and the Smith predictor in tap form,
// 1DOF on e or 2DOF with r taps (runtime::Smith: its ring buffers get the smallest power-of-two
// capacity above the largest lag; the outputs do not depend on the capacity), and the 2DOF Smith
// predictor in its own structure (runtime::SmithRst: the law and the model as two Rst blocks,
// NAME_law_* and NAME_model_*, and a ring of the model's output; SmithRstRuntimeParams).
// Coefficients are derived by runtime::derive(), so they are the very numbers the runtime
// uses, printed in the shortest form that reads back to the same value.  Units: double and
// float take and return physical units; Q31 works in units of y_full_scale (r, y) and
// u_full_scale (u), stated in the header.  A comment block records the origin (method, plant,
// Ts, discretization).  Q31 gains are (mantissa, right shift) pairs; the arithmetic right shift
// of negative int64_t is what gcc/clang/armcc do (C99 leaves it to the compiler).
// The C compiles clean under gcc and clang -std=c99 -Wall -Wextra -Wpedantic
// -Wdouble-promotion -Werror (tests/codegen); compile it, like the runtime, with
// -ffp-contract=off (docs/runtime.md, "FMA contraction").
#include <string>
#include <vector>

#include "twodof/control/rst.hpp"
#include "twodof/control/smith.hpp"
#include "twodof/runtime/pid2.hpp"
#include "twodof/runtime/rst.hpp"
#include "twodof/runtime/smith.hpp"
#include "twodof/runtime/smith_rst.hpp"
#include "twodof/runtime/switching_pi.hpp"

namespace twodof::codegen {

enum class CType { f64, f32, q31 };

/// "double" | "float" | "q31"; throws std::invalid_argument naming "type" otherwise.
CType ctype_from_string(const std::string& name);
const char* to_string(CType t);

/// Where the controller came from, for the header comment.
struct COrigin {
  std::string method;  ///< e.g. "rst", or "given in [controller]"
  std::string plant;   ///< e.g. "5/(40 s^3 + 54 s^2 + 15 s + 1)"
  std::string notes;   ///< anything else (discretization, limits), one line
};

struct CFiles {
  std::string header;  ///< NAME.h
  std::string source;  ///< NAME.c
  /// Rst only: the realization chosen and its figure, one line, e.g. "delta (kappa = 1.55e+05,
  /// kappa u = 0.0093 > 1e-06; step D = 2^-10)" (also in the header comment); empty otherwise.
  std::string realization;
};

/// The shortest decimal C literal that reads back to exactly v (HUGE_VAL for infinities,
/// negative values parenthesised), for double and float (with the f suffix).
std::string c_double_literal(double v);
std::string c_float_literal(float v);

/// The runtime's RST parameters of any degree (RstParams<N> fixes N at compile time).  (Not
/// twodof::RstSpec, the specification of an RST pole-placement design.)
struct RstRuntimeParams {
  std::vector<double> R, S, T;  ///< descending powers of z; deg S, deg T <= deg R
  std::vector<double> Ao;       ///< observer polynomial, monic, deg = deg R (empty: z^deg R)
  double Ts = 0.0;
  double u_min = -HUGE_VAL, u_max = HUGE_VAL;
  double y_full_scale = 1.0, u_full_scale = 1.0;  ///< Q31 only
  bool anti_windup = true;
  /// The realization (runtime::RstForm): automatic picks the delta form where the coefficient
  /// form's rounding (runtime::rst_conditioning) would cost more than 1e-6 relative.
  runtime::RstForm form = runtime::RstForm::automatic;
};

/// The runtime's Smith tap form (runtime::SmithParams without its compile-time sizes):
/// u_k = -sum F u_{k-lag} + sum H u_{k-lag} + sum G e_{k-lag}; with GT non-empty (the 2DOF
/// predictor) u_k = -sum F u + sum H u + sum GT r_{k-lag} - sum G y_{k-lag}.  Codegen's limits:
/// 64 taps per list, lags up to 1023.
struct SmithRuntimeParams {
  std::vector<runtime::SmithTap> F, H, G, GT;
  double Ts = 0.0;
  double u_min = -HUGE_VAL, u_max = HUGE_VAL;
  double y_full_scale = 1.0, u_full_scale = 1.0;  ///< Q31 only
  bool anti_windup = true;  ///< runtime::SmithParams::anti_windup: F on the past unsaturated v
};

/// The 2DOF Smith predictor in its own structure (runtime::SmithRst, runtime/smith_rst.hpp): the
/// model D1 = B/A (B padded to as many coefficients as A, B[0] = 0), the dead time d, the law
/// R u = T r - S y_c (Ao its observer, empty: z^deg R).  Codegen's limits: degrees up to 16, d up
/// to 1023.  The C holds the law and the model as two runtime::Rst blocks (NAME_law_*,
/// NAME_model_*), a ring of the model's output and NAME_reset_to, NAME_retune, NAME_set_limits.
struct SmithRstRuntimeParams {
  std::vector<double> A, B;  ///< descending powers of z
  int d = 0;
  std::vector<double> R, S, T, Ao;
  double Ts = 0.0;
  double u_min = -HUGE_VAL, u_max = HUGE_VAL;
  double y_full_scale = 1.0, u_full_scale = 1.0;  ///< Q31 only: r, y, y_c, ym; u
  bool anti_windup = true;                        ///< the law's observer form
  runtime::RstForm form = runtime::RstForm::automatic;        ///< the law's realization
  runtime::RstForm model_form = runtime::RstForm::automatic;  ///< the model's
};

/// A name usable as a C identifier prefix: [A-Za-z_][A-Za-z0-9_]*.
bool is_c_identifier(const std::string& name);

/// Throws std::invalid_argument naming the parameter (runtime::derive's status, or "name").
CFiles generate_c(const runtime::Pid2Params& p, CType type, const std::string& name,
                  const COrigin& origin);
CFiles generate_c(const RstRuntimeParams& p, CType type, const std::string& name, const COrigin& origin);
CFiles generate_c(const runtime::SwitchingPiParams& p, CType type, const std::string& name,
                  const COrigin& origin);
CFiles generate_c(const SmithRuntimeParams& p, CType type, const std::string& name, const COrigin& origin);
CFiles generate_c(const SmithRstRuntimeParams& p, CType type, const std::string& name, const COrigin& origin);

/// RstRuntimeParams of a control-layer Rst (S and T padded to deg R), with limits to add.
RstRuntimeParams rst_runtime_params(const Rst& K);
/// The equivalent RST of a Smith predictor with its anti-windup observer Ao = P.observer()
/// (control/smith.hpp): the saturated loop of the tap form, as one RST.
RstRuntimeParams rst_runtime_params(const SmithPredictor& P);

/// SmithRuntimeParams of a control-layer predictor: the non-zero taps of smith_taps(P), in order (what
/// sim/ hands runtime::Smith); a 2DOF predictor (P.two_dof()) gets its r taps GT as well.
SmithRuntimeParams smith_runtime_params(const SmithPredictor& P);
/// The two runtime::Rst blocks of the structure (runtime/smith_rst.hpp smith_rst_detail): the law
/// on (r, y_c) with p's limits and full scales, and the model (R = A, T = z B, S = 0, no limits,
/// no anti-windup; its input u in u_full_scale, output ym in y_full_scale: the full scales swapped).
struct SmithRstBlocks {
  RstRuntimeParams law, model;
};
SmithRstBlocks smith_rst_blocks(const SmithRstRuntimeParams& p);
/// SmithRstRuntimeParams of a control-layer predictor (control/smith.hpp smith_rst_params() for
/// vectors): A, B padded, d, R, S, and T (S for the 1DOF predictor), Ts; limits and full scales to add.
SmithRstRuntimeParams smith_rst_runtime_params(const SmithPredictor& P);

}  // namespace twodof::codegen
