// src/codegen/c_codegen.cpp -- C99 emitter (include/twodof/codegen/c_codegen.hpp).  Every
// expression is built as the same tree the runtime evaluates (runtime/pid2.hpp, rst.hpp,
// switching_pi.hpp, smith.hpp), so that the generated code repeats the runtime's arithmetic
// operation for operation.  The generated C is written for review: every controlling
// expression is Boolean, every operation is parenthesised, every branch is a block (the
// cppcheck MISRA C:2012 addon's findings that remain are justified in docs/runtime.md).
#include "twodof/codegen/c_codegen.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>

#include "twodof/lti/discretize.hpp"
#include "twodof/runtime/rst.hpp"
#include "runtime_params.hpp"

namespace twodof::codegen {

using detail::kSmithMaxLag;
using detail::kSmithMaxTaps;
using detail::rst_params_n;
using detail::with_rst_order;

CType ctype_from_string(const std::string& name) {
  if (name == "double") return CType::f64;
  if (name == "float") return CType::f32;
  if (name == "q31") return CType::q31;
  throw std::invalid_argument("type: must be double, float or q31, got \"" + name + "\"");
}

const char* to_string(CType t) {
  switch (t) {
    case CType::f64: return "double";
    case CType::f32: return "float";
    case CType::q31: return "q31";
  }
  return "?";
}

bool is_c_identifier(const std::string& name) {
  if (name.empty() || name.size() > 63) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(name[0])) return false;
  for (char c : name)
    if (!alpha(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

namespace {

// The shortest decimal that reads back to exactly v (std::to_chars without a precision), as a
// C literal of the type: infinities by name, a ".0" where the digits alone would read as an
// integer, the suffix, negative values parenthesised.
template <class F>
std::string shortest_literal(F v, const char* infinity, const char* suffix) {
  if (std::isinf(v)) return v > 0 ? infinity : "(-" + std::string(infinity) + ")";
  char b[40];
  const auto res = std::to_chars(b, b + sizeof b, v);
  std::string s(b, res.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  s += suffix;
  return v < 0 ? "(" + s + ")" : s;
}

}  // namespace

std::string c_double_literal(double v) { return shortest_literal(v, "HUGE_VAL", ""); }
std::string c_float_literal(float v) { return shortest_literal(v, "HUGE_VALF", "f"); }

namespace {

void require(const runtime::Status& s) {
  if (!s.ok()) throw std::invalid_argument(std::string(s.field) + ": " + s.problem);
}

std::string int_literal(std::int32_t v) {
  // INT32_MIN has no literal of type int: write it as an expression
  return v == INT32_MIN ? "(-2147483647 - 1)" : (v < 0 ? "(" + std::to_string(v) + ")" : std::to_string(v));
}

// Struct members of type T, one declaration each.
std::string members(const std::string& T, std::initializer_list<std::string> names) {
  std::string m;
  for (const std::string& n : names) m += "  " + T + " " + n + ";\n";
  return m;
}

// Literals and operations of one scalar type, as C source text.  A gain is an expression of
// the gain type: the scalar itself for double and float, for Q31 a struct {m, sh} (mantissa
// and right shift, runtime::Q31Gain with sh = 31 - shift).
class Emitter {
 public:
  /// prefix: the controller's name; the helpers of its .c file are NAME_q31_add etc., so that
  /// several generated controllers in one program have distinct internal names (MISRA 5.9).
  Emitter(CType t, const std::string& prefix) : t_(t), p_(prefix + "_") {}
  /// The name of the file's helper h (NAME_h).
  std::string fn(const std::string& h) const { return p_ + h; }

  const char* type() const { return t_ == CType::f64 ? "double" : (t_ == CType::f32 ? "float" : "int32_t"); }
  bool fixed() const { return t_ == CType::q31; }
  CType ctype() const { return t_; }

  // A signal-valued constant: the exact literal of the runtime's value.
  std::string value(double v) const { return c_double_literal(v); }
  std::string value(float v) const { return c_float_literal(v); }
  std::string value(runtime::Q31 v) const { return int_literal(v.raw); }
  // A gain constant (an initializer for Q31).
  std::string gain(double g) const { return c_double_literal(g); }
  std::string gain(float g) const { return c_float_literal(g); }
  std::string gain(runtime::Q31Gain g) const {
    std::string s = "{";  // appended piecewise: "{" + ... trips gcc 12's -Wrestrict (a false positive)
    s += int_literal(g.mant);
    s += ", ";
    s += std::to_string(31 - g.shift);
    s += "}";
    return s;
  }

  /// Q31: the gain expression k has the right shift sh wherever this emitter writes it (the
  /// design's shift, a literal in the generated code: a product by a constant shift is a
  /// multiply-accumulate and three shifts on a Cortex-M4, against some 25 instructions for a
  /// shift known only at run time).
  void fix_shift(const std::string& k, runtime::Q31Gain g) { shifts_[k] = 31 - g.shift; }
  /// Q31: the right shift of the gain expression k, a literal when fixed.
  std::string shift(const std::string& k) const {
    const auto it = shifts_.find(k);
    return it == shifts_.end() ? k + ".sh" : std::to_string(it->second);
  }
  /// g x; Q31 at a fixed shift of 31 or more (|g| < 1) without the saturation: |m| < 2^31
  /// (check() refuses m = INT32_MIN), so |m x + 2^(sh-1)| < 2^62 and the shifted product fits
  /// (the saturation that a constant mantissa let the compiler drop, and a run-time one cannot).
  std::string mul(const std::string& k, const std::string& x) const {
    if (!fixed()) return "(" + k + " * " + x + ")";
    const auto it = shifts_.find(k);
    const char* h = it != shifts_.end() && it->second >= 31 ? "q31_gain_n" : "q31_gain";
    return fn(h) + "(" + k + ".m, " + shift(k) + ", " + x + ")";
  }
  std::string add(const std::string& a, const std::string& b) const {
    return fixed() ? fn("q31_add") + "(" + a + ", " + b + ")" : "(" + a + " + " + b + ")";
  }
  std::string sub(const std::string& a, const std::string& b) const {
    return fixed() ? fn("q31_sub") + "(" + a + ", " + b + ")" : "(" + a + " - " + b + ")";
  }
  std::string neg(const std::string& a) const { return fixed() ? fn("q31_neg") + "(" + a + ")" : "(-" + a + ")"; }
  std::string zero() const { return fixed() ? "0" : (t_ == CType::f32 ? "0.0f" : "0.0"); }
  // NAN is a float constant: the cast keeps double code clean of -Wdouble-promotion
  std::string nan() const { return t_ == CType::f32 ? "((float)NAN)" : "((double)NAN)"; }
  /// runtime::flush_subnormal: x, or 0 below the smallest normal magnitude (Q31: x).
  std::string flush(const std::string& x) const { return fixed() ? x : fn("flush") + "(" + x + ")"; }
  /// runtime::clamp(x, lo, hi).
  std::string clamp(const std::string& x, const std::string& lo, const std::string& hi) const {
    return fn("clamp") + "(" + x + ", " + lo + ", " + hi + ")";
  }

 private:
  CType t_;
  std::string p_;
  std::map<std::string, int> shifts_;  // fix_shift()
};

// The helpers a .c file may need; only those its body uses are emitted (an unused static
// function is a warning under clang -Wall).
struct Helper {
  const char* name;  // searched as "name("
  const char* text;
};

std::string helper_text(const Emitter& E, const std::string& body) {
  std::string h;
  const auto uses = [&](const char* n) { return body.find(E.fn(n) + "(") != std::string::npos; };
  const std::string half = "  const uint32_t n = (uint32_t)sh - 1U;\n  const uint64_t h = (uint64_t)1U << n;\n"
                           "  const int64_t half = (int64_t)h;\n";
  const std::string sat = E.fn("q31_sat");
  if (E.fixed()) {
    h += "/* Saturating Q31 (runtime/fixed_point.hpp): never wraps; a gain is a mantissa and a right\n"
         "   shift, the product rounded half up; >> of a negative int64_t is arithmetic and a uint32_t\n"
         "   above INT32_MAX converts to int32_t modulo 2^32 (gcc, clang). */\n";
    if (uses("q31_gain") || uses("q31_neg"))
      h += "static inline int32_t " + sat + "(int64_t v) {\n"
           "  int32_t r;\n"
           "  if (v > (int64_t)INT32_MAX) {\n    r = (int32_t)INT32_MAX;\n  } else if (v < (int64_t)INT32_MIN) {\n"
           "    r = (int32_t)INT32_MIN;\n  } else {\n    r = (int32_t)v;\n  }\n  return r;\n}\n";
    // a + b and a - b saturated, in 32 bits: the wrapped sum, replaced by the limit of a's sign
    // when it overflowed (the operands' signs agree (add) or differ (sub) and the result's does
    // not); the same values as the 64-bit sum saturated, at a third of its instructions on a
    // Cortex-M4 and a quarter on an M0
    const auto addsub = [&](const char* n, const char* op, const char* ovf) {
      return "static inline int32_t " + E.fn(n) + "(int32_t a, int32_t b) {\n  const uint32_t s = (uint32_t)a " + op +
             " (uint32_t)b;\n  const uint32_t lim = ((uint32_t)a >> 31) + 0x7FFFFFFFU; /* INT32_MAX or INT32_MIN */\n"
             "  const uint32_t r = ((" + ovf + ") != 0U) ? lim : s;\n  return (int32_t)r;\n}\n";
    };
    if (uses("q31_add")) h += addsub("q31_add", "+", "(((uint32_t)a ^ s) & ((uint32_t)b ^ s)) >> 31");
    if (uses("q31_sub")) h += addsub("q31_sub", "-", "(((uint32_t)a ^ (uint32_t)b) & ((uint32_t)a ^ s)) >> 31");
    if (uses("q31_neg")) h += "static inline int32_t " + E.fn("q31_neg") + "(int32_t a) { return " + sat + "(-(int64_t)a); }\n";
    if (uses("q31_gain"))
      h += "/* g x for the gain g = m 2^-sh; sh is a literal at the per-sample calls (constant shifts) */\n"
           "static inline int32_t " + E.fn("q31_gain") + "(int32_t m, int32_t sh, int32_t x) {\n" + half +
           "  return " + sat + "((((int64_t)m * (int64_t)x) + half) >> sh);\n}\n";
    if (uses("q31_gain_n"))
      h += "/* the same for sh >= 31 and m != INT32_MIN (|g| < 1): the product always fits */\n"
           "static inline int32_t " + E.fn("q31_gain_n") + "(int32_t m, int32_t sh, int32_t x) {\n" + half +
           "  return (int32_t)((((int64_t)m * (int64_t)x) + half) >> sh);\n}\n";
  } else if (uses("flush")) {
    const bool f = E.ctype() == CType::f32;
    const std::string T = E.type();
    h += "/* runtime::flush_subnormal: a state below the smallest normal magnitude becomes 0. */\n"
         "static " + T + " " + E.fn("flush") + "(" + T + " x) {\n  return (" + (f ? "fabsf" : "fabs") + "(x) < " +
         (f ? "FLT_MIN" : "DBL_MIN") + ") ? " + E.zero() + " : x;\n}\n";
  }
  if (uses("clamp")) {
    const std::string T = E.type();
    h += "/* runtime::clamp: max then min; lo <= hi. */\n"
         "static " + T + " " + E.fn("clamp") + "(" + T + " x, " + T + " lo, " + T + " hi) {\n"
         "  const " + T + " a = (lo < x) ? x : lo;\n  return (a < hi) ? a : hi;\n}\n";
  }
  return h.empty() ? h : h + "\n";
}

// runtime::integrate (runtime/anti_windup.hpp): x += inc under the protection `mode`.
std::string integrate_lines(const Emitter& E, runtime::AntiWindup mode, const std::string& x,
                            const std::string& inc, const std::string& ar, const std::string& ua,
                            const std::string& v, const std::string& indent) {
  switch (mode) {
    case runtime::AntiWindup::back_calculation:
      return indent + x + " = " + E.add(E.add(x, inc), E.mul(ar, E.sub(ua, v))) + ";\n";
    case runtime::AntiWindup::clamping:
      return indent + "if (!(((" + v + " > " + ua + ") && (" + inc + " > " + E.zero() + ")) || ((" + v + " < " + ua +
             ") && (" + inc + " < " + E.zero() + ")))) {\n" + indent + "  " + x + " = " + E.add(x, inc) + ";\n" +
             indent + "}\n";
    case runtime::AntiWindup::none: break;
  }
  return indent + x + " = " + E.add(x, inc) + ";\n";
}

// The test by which NAME_retune refuses the gain expression x of a new coefficient set: not
// finite, or (Q31) a shift outside [1, 62], a mantissa of INT32_MIN, or a non-zero gain at
// another shift than the code's literal (a zero gain's product is 0 at every shift in [1, 62]).
std::string gain_refused(const Emitter& E, const std::string& x) {
  if (!E.fixed()) return "isfinite(" + x + ") == 0";
  return "(" + x + ".sh < 1) || (" + x + ".sh > 62) || (" + x + ".m == INT32_MIN) || ((" + x + ".m != 0) && (" + x +
         ".sh != " + E.shift(x) + "))";
}

const char* anti_windup_name(runtime::AntiWindup a) {
  switch (a) {
    case runtime::AntiWindup::none: return "none";
    case runtime::AntiWindup::back_calculation: return "back-calculation";
    case runtime::AntiWindup::clamping: return "clamping";
  }
  return "?";
}

// origin with `what` (the controller's own description) in front of its notes.
COrigin noted(const COrigin& origin, const std::string& what, double u_min, double u_max) {
  std::ostringstream note;
  note << what << "; u in [" << u_min << ", " << u_max << "]" << (origin.notes.empty() ? "" : "; ") << origin.notes;
  COrigin o = origin;
  o.notes = note.str();
  return o;
}

// The body's static helpers are written with their short names; each call `helper(` that starts
// a word gets the prefix (NAME_), and clamp_value becomes the numeric type's clamp function.
// A plain scan instead of std::regex: the same renaming, without the ~20 of this file's 136
// CPU-s of compile time under the sanitizers at -O1 that <regex> cost (the slowest file of the
// library).
std::string prefix_helper_calls(const std::string& body, const std::string& prefix,
                                const std::string& clamp_function) {
  static constexpr std::string_view kHelpers[] = {"apply_mode", "rate_bounds", "bounds",
                                                  "poison", "clear", "advance",
                                                  "update_general", "check", "clamp_value"};
  const auto word_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  };
  std::string out;
  out.reserve(body.size() + body.size() / 8);
  std::size_t i = 0;
  while (i < body.size()) {
    bool renamed = false;
    if (i == 0 || !word_char(body[i - 1])) {
      for (const std::string_view helper : kHelpers) {
        const std::size_t end = i + helper.size();  // the call's "(" is at end
        if (end >= body.size() || body[end] != '(' || body.compare(i, helper.size(), helper) != 0) continue;
        out += helper == "clamp_value" ? clamp_function : prefix + std::string(helper);
        out += '(';
        i = end + 1;
        renamed = true;
        break;
      }
    }
    if (!renamed) out += body[i++];
  }
  // a call already written with the prefix still goes to the clamp function
  const std::string prefixed_clamp = prefix + "clamp_value(";
  for (std::size_t at = out.find(prefixed_clamp); at != std::string::npos;
       at = out.find(prefixed_clamp, at))
    out.replace(at, prefixed_clamp.size(), clamp_function + "("), at += clamp_function.size() + 1;
  return out;
}

// The scalar's emitter and the names of the generated API for the prefix `name`.
struct Api {
  Api(CType type, const std::string& prefix) : E(type, prefix), name(prefix), Ty(E.type()), gain_owner(prefix) {}
  /// A block of owner's controller (NAME_block_*: the Smith structure's law and model), with
  /// owner's helpers and gain type.
  Api(const Api& owner, const std::string& block)
      : E(owner.E), name(owner.name + "_" + block), Ty(owner.Ty), gain_owner(owner.name) {}
  Emitter E;
  std::string name;
  const char* Ty;
  std::string gain_owner;  ///< NAME of the NAME_gain type
  /// The name of the constant n (NAME_n).
  std::string K(const std::string& n) const { return name + "_" + n; }
  std::string state() const { return name + "_state"; }
  /// The gain type: the scalar, or NAME_gain (Q31).
  std::string gain_type() const { return E.fixed() ? gain_owner + "_gain" : std::string(Ty); }
  std::string init() const { return "void " + name + "_init(" + state() + "* s) {\n"; }
  std::string compute() const {
    return std::string(Ty) + " " + name + "_compute(" + state() + "* s, " + Ty + " r, " + Ty + " y) {\n";
  }
  std::string update() const { return "void " + name + "_update(" + state() + "* s, " + Ty + " u_applied) {\n"; }
  /// fault(): the flag, or (floating point) also a NaN-poisoned state `poisoned`.
  std::string fault(const std::string& poisoned) const {
    std::string test = "(s->fault != 0)";
    if (!poisoned.empty()) test = "(" + test + " || (isfinite(" + poisoned + ") == 0))";
    return "int " + name + "_fault(const " + state() + "* s) {\n  return " + test + " ? 1 : 0;\n}\n";
  }
  /// The .c file: the origin comment, the includes, the helpers the body uses, the body.  The
  /// body's static functions (written with their short names) get the NAME_ prefix, so that
  /// several generated controllers in one program have distinct internal names (MISRA 5.9).
  std::string source(const std::string& comment, const std::string& body) const {
    return source_named(comment, named(body));
  }
  /// body with its static functions named NAME_f (clamp_value: the emitter's clamp helper).
  std::string named(const std::string& body) const {
    return prefix_helper_calls(body, name + "_", E.fn("clamp"));
  }
  /// The .c file of an already named body.
  std::string source_named(const std::string& comment, const std::string& named_body) const {
    return comment + "#include \"" + name + ".h\"\n\n#include <float.h>\n#include <math.h>\n\n" +
           helper_text(E, named_body) + named_body;
  }
};

// The units the generated functions take and return (issue 10: the full scales are Q31's).
// Q31: states names the state's members in each unit (issue 15 sec. 3: the header states the
// scaling of every input, output and state).
std::string units_text(CType type, double y_full_scale, double u_full_scale, const std::string& states) {
  if (type != CType::q31)
    return " * Units: r, y and u are physical (the plant's output and input units); y_full_scale and\n"
           " * u_full_scale do not apply to double or float.\n";
  return " * Units (Q31): r = raw 2^-31 y_full_scale, likewise y, and u = raw 2^-31 u_full_scale, with\n"
         " * y_full_scale = " + c_double_literal(y_full_scale) + " and u_full_scale = " +
         c_double_literal(u_full_scale) + " (physical units); every signal must stay inside its full\n"
         " * scale, and u_full_scale must bound every term of the output sum (docs/runtime.md).\n" +
         (states.empty() ? std::string() : " * State scaling (Q31): " + states + "\n");
}

std::string comment_block(const std::string& name, const COrigin& o, const std::string& form,
                          CType type, double Ts, double y_full_scale, double u_full_scale,
                          const std::string& api_lines, const std::string& states) {
  std::ostringstream c;
  c << "/* " << name << " -- generated by `twodof codegen` (C99, no heap). Do not edit.\n"
    << " * Controller: " << form << ", arithmetic " << to_string(type) << ", Ts = "
    << c_double_literal(Ts) << " s\n"
    << " * Design method: " << (o.method.empty() ? "(not recorded)" : o.method) << "\n"
    << " * Plant: " << (o.plant.empty() ? "(not recorded)" : o.plant) << "\n";
  if (!o.notes.empty()) c << " * " << o.notes << "\n";
  c << units_text(type, y_full_scale, u_full_scale, states)
    << " * Matches twodof::runtime sample for sample (double/float: same operations, same order;\n"
    << " * compile both without FMA contraction, -ffp-contract=off; q31: bit-identical).\n"
    << " * Use: u = " << name << "_compute(&s, r, y); apply u (or a further limited value u_a);\n"
    << " * " << name << "_update(&s, u_a)." << (api_lines.empty() ? "" : "\n" + api_lines) << "\n */\n";
  return c.str();
}

std::string include_guard(const std::string& name) {
  std::string guard = name;
  for (char& ch : guard) ch = static_cast<char>(ch >= 'a' && ch <= 'z' ? ch - 'a' + 'A' : ch);
  return guard + "_H";
}

// The header: types (the gain type for Q31, `types`), the state struct, the declarations.
std::string header_text(const Api& api, const std::string& comment, const std::string& types,
                        const std::string& fields, const std::string& decls) {
  const std::string guard = include_guard(api.name);
  std::ostringstream h;
  h << comment << "#ifndef " << guard << "\n#define " << guard << "\n\n#include <stdint.h>\n\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  if (api.E.fixed()) h << "/* a Q31 gain: g = m 2^-sh (runtime::Q31Gain, sh = 31 - shift) */\ntypedef struct {\n  int32_t m;\n  int32_t sh;\n} " << api.name << "_gain;\n\n";
  h << types << "typedef struct {\n" << fields << "} " << api.state() << ";\n\n" << decls << "\n"
    << "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << guard << " */\n";
  return h.str();
}

// The common declarations: init, compute, update, fault.
std::string basic_decls(const Api& a) {
  const std::string S = a.state(), T = a.Ty;
  return "void " + a.name + "_init(" + S + "* s);\n" + T + " " + a.name + "_compute(" + S + "* s, " + T + " r, " + T +
         " y);\nvoid " + a.name + "_update(" + S + "* s, " + T + " u_applied);\nint " + a.name + "_fault(const " + S +
         "* s);\n";
}

// runtime::derive's coefficients of p; its status, when not ok, as std::invalid_argument.
template <class Coeffs, class Params>
Coeffs derived(const Params& p) {
  Coeffs k;
  require(runtime::derive(p, k));
  return k;
}

// ---- Pid2 ----------------------------------------------------------------------------------
// runtime::Pid2 (runtime/pid2.hpp), function by function: the coefficients live in the state
// (s->k), so that retune and set_limits change them at run time; NAME_COEFFS holds the design's.

template <class T>
CFiles pid2_files(const runtime::Pid2Params& p, const Api& api, const COrigin& origin) {
  const auto k = derived<runtime::Pid2Coeffs<T>>(p);
  Emitter E = api.E;
  const std::string Ty = api.Ty, N = api.name, S = api.state(), Gt = api.gain_type();
  const bool fl = !E.fixed();
  static constexpr const char* kGains[] = {"c0", "c1", "c1s", "ad", "gr", "gy", "bi", "ar", "wr", "wy"};
  if constexpr (std::is_same_v<T, runtime::Q31>) {
    // Q31: every gain at its design shift, in force (s->k) and offered to retune (k): retune
    // refuses other shifts (check()), so the shifts are literals of the code
    const runtime::Q31Gain g[] = {k.c0, k.c1, k.c1s, k.ad, k.gr, k.gy, k.bi, k.ar, k.wr, k.wy};
    for (int i = 0; i < 10; ++i) {
      E.fix_shift(std::string("s->k.") + kGains[i], g[i]);
      E.fix_shift(std::string("k->") + kGains[i], g[i]);
    }
  }
  std::ostringstream what;
  what << "Pid2 Kp = " << p.Kp << ", Ki = " << p.Ki << ", Kd = " << p.Kd << ", Tf = " << p.Tf
       << ", b = " << p.b << ", c = " << p.c << "; " << twodof::to_string(p.method) << "; anti-windup "
       << anti_windup_name(p.anti_windup) << (k.rate_limited ? "; rate limit " + c_double_literal(p.rate_max) + " /s" : "");
  const std::string api_lines =
      " * " + N + "_init(&s) starts from rest at u = 0 (bumpless at the first sample); " + N + "_reset(&s, u0)\n"
      " * and " + N + "_reset_to(&s, u0, r0, y0) (a loop at rest at r0, y0 with output u0) restart it;\n"
      " * " + N + "_set_manual(&s, u) / " + N + "_set_auto(&s) switch the mode bumplessly; " + N + "_retune(&s, &k)\n"
      " * swaps in new coefficients and " + N + "_set_limits(&s, lo, hi) new limits, both bumpless (0: done,\n"
      " * -1: refused).  The design's coefficients are " + N + "_COEFFS." +
      (fl ? std::string()
          : "\n * Q31: every gain's shift is a constant of this code (" + N + "_COEFFS's); " + N + "_retune refuses a\n"
            " * set in which a non-zero gain has another shift (regenerate for gains of other binades).");
  const std::string comment = comment_block(N, noted(origin, what.str(), p.u_min, p.u_max), "2DOF PID (runtime::Pid2)",
                                            E.ctype(), p.Ts, p.y_full_scale, p.u_full_scale, api_lines,
                                            "r, y in units of y_full_scale; xi, w, v, lo, u, hi, mlo, mhi,\n"
                                            " * u_manual and the coefficients' u_min, u_max, du in units of u_full_scale; the gains\n"
                                            " * c0, c1, c1s, gr, gy, bi, wr, wy from y units to u units, ad and ar dimensionless.");
  // types and state
  const std::string types =
      "/* runtime::Pid2Coeffs: v = c0 r - c1 y + xi + w (c1s for c1 at the first sample after a\n"
      "   reset); update: w = ad w + gr r + gy y, xi += bi (r - y) (+ ar (u_a - v) with\n"
      "   back-calculation); at rest w = wy y - wr r; limits, rate step du */\n"
      "typedef struct {\n" + members(Gt, {"c0", "c1", "c1s", "ad", "gr", "gy", "bi", "ar", "wr", "wy"}) +
      members(Ty, {"u_min", "u_max", "du"}) +
      "  int rate_limited; /* 1: the output moves at most du per sample */\n"
      "  int anti_windup;  /* 0 none, 1 back-calculation, 2 clamping (runtime::AntiWindup) */\n} " + N + "_coeffs;\n\n";
  const std::string fields =
      "  " + N + "_coeffs k; /* the coefficients in force */\n"
      "  /* last inputs r, y; integral xi; filter memory w; unsaturated output v */\n" +
      members(Ty, {"r", "xi", "y", "w", "v"}) + "  /* bounds of the next compute, last output */\n" +
      members(Ty, {"lo", "u", "hi"}) +
      (fl ? "  /* the mode's integral gains, the gain on y of the next compute */\n" + members(Gt, {"bi", "ar", "k1"})
          : std::string()) +
      "  int mode;    /* anti-windup in force */\n  int manual;  /* 1: manual mode */\n  int fault;\n"
      "  int start;   /* 1: reset done, the first update sets the derivative's memory */\n"
      "  int flush;   /* 1: the last v was below the normal range, update flushes the states */\n"
      "  /* the mode's limits, the operator's value */\n" + members(Ty, {"mlo", "mhi", "u_manual"});
  const std::string decls =
      "extern const " + N + "_coeffs " + N + "_COEFFS;\n\n" + basic_decls(api) +
      "void " + N + "_reset(" + S + "* s, " + Ty + " u0);\n"
      "void " + N + "_reset_to(" + S + "* s, " + Ty + " u0, " + Ty + " r0, " + Ty + " y0);\n"
      "int " + N + "_retune(" + S + "* s, const " + N + "_coeffs* k);\n"
      "int " + N + "_set_limits(" + S + "* s, " + Ty + " u_min, " + Ty + " u_max);\n"
      "void " + N + "_set_manual(" + S + "* s, " + Ty + " u_manual);\n"
      "void " + N + "_set_auto(" + S + "* s);\n"
      "int " + N + "_manual(const " + S + "* s);\n";

  const auto K = [](const char* f) { return std::string("s->k.") + f; };
  // the gain on y of the next compute, the integral step and the tracking gain of the mode:
  // fields for floating point; Q31 selects between the products at their constant shifts
  // (runtime k1_ is c1s exactly while start is set; manual mode's bi is 0 and ar is 1, whose
  // products are 0 and the value itself)
  const std::string k1y = fl ? E.mul("s->k1", "y")
                             : "((s->start != 0) ? " + E.mul(K("c1s"), "y") + " : " + E.mul(K("c1"), "y") + ")";
  const std::string law = E.add(E.add(E.sub(E.mul(K("c0"), "r"), k1y), "s->xi"), "s->w");
  const std::string rmy = E.sub("s->r", "s->y"), uav = E.sub("u_applied", "s->v");
  const std::string inc = fl ? E.mul("s->bi", rmy) : "((s->manual != 0) ? 0 : " + E.mul(K("bi"), rmy) + ")";
  const std::string tracked = fl ? E.mul("s->ar", uav) : "((s->manual != 0) ? " + uav + " : " + E.mul(K("ar"), uav) + ")";
  const auto field = [fl](const std::string& line) { return fl ? line : std::string(); };
  std::ostringstream c;
  c << "const " << N << "_coeffs " << N << "_COEFFS = {\n"
    << "  " << E.gain(k.c0) << ", " << E.gain(k.c1) << ", " << E.gain(k.c1s) << ", " << E.gain(k.ad) << ", "
    << E.gain(k.gr) << ",\n  " << E.gain(k.gy) << ", " << E.gain(k.bi) << ", " << E.gain(k.ar) << ", " << E.gain(k.wr)
    << ", " << E.gain(k.wy) << ",\n  " << E.value(k.u_min) << ", " << E.value(k.u_max) << ", " << E.value(k.du) << ",\n  "
    << (k.rate_limited ? 1 : 0) << ", " << static_cast<int>(k.anti_windup) << "\n};\n\n";
  // the mode's limits and gains (runtime apply_mode), the bounds (bounds, rate_bounds)
  c << "static void apply_mode(" << S << "* s) {\n  if (s->manual != 0) {\n"
    << "    s->mlo = clamp_value(s->u_manual, s->k.u_min, s->k.u_max);\n    s->mhi = s->mlo;\n"
    << field("    s->bi = " + E.zero() + "; /* no integral step */\n    s->ar = " +
             (E.ctype() == CType::f32 ? "1.0f" : "1.0") + "; /* tracking gain 1 */\n")
    << "    s->mode = 1;\n  } else {\n    s->mlo = s->k.u_min;\n    s->mhi = s->k.u_max;\n"
    << field("    s->bi = s->k.bi;\n    s->ar = s->k.ar;\n") << "    s->mode = s->k.anti_windup;\n  }\n}\n\n";
  c << "static void rate_bounds(" << S << "* s) {\n  const " << Ty << " a = " << E.sub("s->u", K("du")) << ";\n"
    << "  const " << Ty << " b = " << E.add("s->u", K("du")) << ";\n"
    << "  s->lo = clamp_value(s->mlo, a, b);\n  s->hi = clamp_value(s->mhi, a, b);\n}\n\n";
  c << "static void bounds(" << S << "* s) {\n  if (s->k.rate_limited != 0) {\n    rate_bounds(s);\n  } else {\n"
    << "    s->lo = s->mlo;\n    s->hi = s->mhi;\n  }\n}\n\n";
  // (Q31 cannot fault: its values are always finite, so it has no poison())
  if (fl) c << "static void poison(" << S << "* s) {\n  s->fault = 1;\n  s->xi = " << E.nan() << ";\n}\n\n";
  c << "static void clear(" << S << "* s, " << Ty << " u0) {\n  s->fault = 0;\n  s->start = 0;\n  s->flush = 0;\n"
    << field("  s->k1 = s->k.c1;\n") << "  s->xi = " << E.zero() << ";\n  s->w = " << E.zero() << ";\n  s->r = " << E.zero()
    << ";\n  s->y = " << E.zero() << ";\n  s->v = u0;\n  apply_mode(s);\n  s->u = clamp_value(u0, s->mlo, s->mhi);\n"
    << "  bounds(s);\n}\n\n";
  // reset, reset_to, init
  c << "void " << N << "_reset(" << S << "* s, " << Ty << " u0) {\n  clear(s, u0);\n  s->xi = s->u;\n  s->start = 1;\n"
    << field("  s->k1 = s->k.c1s; /* the first y enters without its derivative */\n") << "  apply_mode(s);\n}\n\n";
  c << "void " << N << "_reset_to(" << S << "* s, " << Ty << " u0, " << Ty << " r0, " << Ty << " y0) {\n  clear(s, u0);\n"
    << "  s->w = " << E.flush(E.sub(E.mul(K("wy"), "y0"), E.mul(K("wr"), "r0"))) << ";\n"
    << "  s->xi = " << E.sub(E.sub("u0", E.sub(E.mul(K("c0"), "r0"), E.mul(K("c1"), "y0"))), "s->w") << ";\n"
    << "  s->r = r0;\n  s->y = y0;\n}\n\n";
  c << api.init() << "  s->k = " << N << "_COEFFS;\n  s->manual = 0;\n  s->u_manual = " << E.zero() << ";\n"
    << "  " << N << "_reset(s, " << E.zero() << ");\n}\n\n";
  // compute
  c << api.compute() << "  " << Ty << " v;\n  " << Ty << " u;\n";
  if (fl) {
    c << "  v = " << law << ";\n  s->r = r;\n  s->y = y;\n  s->v = v;\n"
      << "  if ((isnormal(v) == 0) && (isfinite(v) == 0)) {\n    poison(s);\n    u = s->u;\n  } else {\n"
      << "    if (isnormal(v) == 0) { /* below the normal range: v now, the states in update */\n"
      << "      v = " << E.zero() << ";\n      s->v = v;\n      s->flush = 1;\n    }\n"
      << "    u = clamp_value(v, s->lo, s->hi);\n    s->u = u;\n  }\n";
  } else {
    c << "  if (s->fault != 0) {\n    u = s->u;\n  } else {\n    v = " << law << ";\n"
      << "    s->r = r;\n    s->y = y;\n    s->v = v;\n    u = clamp_value(v, s->lo, s->hi);\n    s->u = u;\n  }\n";
  }
  c << "  return u;\n}\n\n";
  // update (runtime advance(), update_general())
  c << "static void advance(" << S << "* s, int mode, " << Ty << " u_applied) {\n"
    << "  const " << Ty << " inc = " << inc << ";\n"
    << "  if (mode == 1) {\n    s->xi = " << E.add(E.add("s->xi", "inc"), tracked) << ";\n"
    << "  } else if (mode == 2) {\n" << integrate_lines(E, runtime::AntiWindup::clamping, "s->xi", "inc", "s->ar", "u_applied", "s->v", "    ")
    << "  } else {\n" << integrate_lines(E, runtime::AntiWindup::none, "s->xi", "inc", "s->ar", "u_applied", "s->v", "    ")
    << "  }\n  s->w = " << E.add(E.add(E.mul(K("ad"), "s->w"), E.mul(K("gr"), "s->r")), E.mul(K("gy"), "s->y"))
    << ";\n}\n\n";
  c << "static void update_general(" << S << "* s, " << Ty << " u_applied) {\n  if (s->start != 0) {\n"
    << "    s->start = 0;\n    s->w = " << E.flush(E.mul(K("wy"), "s->y")) << ";\n" << field("    s->k1 = s->k.c1;\n")
    << "  }\n"
    << (fl ? "  if (isfinite(u_applied) == 0) {\n    poison(s);\n  }\n" : "")
    << "  advance(s, s->mode, u_applied);\n"
    << "  if (s->flush != 0) {\n    s->flush = 0;\n    s->xi = " << E.flush("s->xi") << ";\n    s->w = " << E.flush("s->w")
    << ";\n  }\n  apply_mode(s);\n  bounds(s);\n}\n\n";
  c << api.update() << "  if ((s->mode != 1) || (s->start != 0) || (s->flush != 0)) {\n"
    << "    update_general(s, u_applied);\n  } else {\n    advance(s, 1, u_applied);\n"
    << "    if (s->k.rate_limited != 0) {\n      rate_bounds(s);\n    }\n  }\n}\n\n";
  // retune, set_limits, the mode
  c << "static int check(const " << N << "_coeffs* k) {\n";
  c << "  int ok = 1;\n";
  for (const char* g : kGains) c << "  if (" << gain_refused(E, std::string("k->") + g) << ") {\n    ok = 0;\n  }\n";
  c << "  if (!(k->u_min < k->u_max)) {\n    ok = 0;\n  }\n"
    << "  if ((k->rate_limited != 0) && !(k->du > " << E.zero() << ")) {\n    ok = 0;\n  }\n"
    << "  if ((k->anti_windup < 0) || (k->anti_windup > 2)) {\n    ok = 0;\n  }\n  return ok;\n}\n\n";
  c << "int " << N << "_retune(" << S << "* s, const " << N << "_coeffs* k) {\n  int done = -1;\n"
    << "  if (check(k) != 0) {\n"
    << "    s->xi = " << E.add("s->xi", E.sub(E.sub(E.mul(K("c0"), "s->r"), E.mul(K("c1"), "s->y")),
                                              E.sub(E.mul("k->c0", "s->r"), E.mul("k->c1", "s->y")))) << ";\n"
    << "    s->k = *k;\n"
    << field("    if (s->start != 0) {\n      s->k1 = s->k.c1s;\n    } else {\n      s->k1 = s->k.c1;\n    }\n")
    << "    apply_mode(s);\n    bounds(s);\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << "int " << N << "_set_limits(" << S << "* s, " << Ty << " u_min, " << Ty << " u_max) {\n  int done = -1;\n"
    << "  if (u_min < u_max) {\n    const " << Ty << " u = clamp_value(s->u, u_min, u_max);\n"
    << "    s->k.u_min = u_min;\n    s->k.u_max = u_max;\n"
    << "    if ((s->manual == 0) && (s->start == 0)) {\n      s->xi = " << E.add("s->xi", E.sub("u", "s->v")) << ";\n"
    << "    } else if (s->start != 0) {\n      s->xi = u; /* the start's integral is the held output */\n"
    << "    } else {\n      /* manual: the integral tracks the applied value */\n    }\n"
    << "    s->u = u;\n    apply_mode(s);\n    bounds(s);\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << "void " << N << "_set_manual(" << S << "* s, " << Ty << " u_manual) {\n  s->manual = 1;\n"
    << "  s->u_manual = u_manual;\n  apply_mode(s);\n  bounds(s);\n}\n\n"
    << "void " << N << "_set_auto(" << S << "* s) {\n  s->manual = 0;\n  apply_mode(s);\n  bounds(s);\n}\n\n"
    << "int " << N << "_manual(const " << S << "* s) {\n  return s->manual;\n}\n\n";
  c << api.fault(fl ? "s->xi" : "");
  return {header_text(api, comment, types, fields, decls), api.source(comment, c.str()), {}};
}

// ---- Rst -----------------------------------------------------------------------------------
// runtime::Rst (runtime/rst.hpp): transposed direct form with the observer-form anti-windup;
// the coefficients live in the state (s->k) so that NAME_retune can swap them (runtime
// apply_staged(u_applied), bumpless) and NAME_set_limits change the limits.

// The realization runtime::derive picks for T, and the figure behind it (runtime/rst.hpp).
struct RstRealization {
  runtime::RstForm form;
  runtime::RstConditioning cond;
  double unit;  // rounding_unit<T>()
};

template <class T, int N>
RstRealization rst_realization(const runtime::RstParams<N>& p) {
  runtime::RstCoeffs<T, N> k;
  require(runtime::derive(p, k));
  return {k.form, runtime::rst_conditioning<N>(p), runtime::rounding_unit<T>()};
}

std::string rst_realization_text(const RstRealization& r) {
  std::ostringstream o;
  o << std::setprecision(3) << runtime::to_string(r.form) << " (kappa = " << r.cond.kappa << ", kappa u = " << r.cond.kappa * r.unit
    << (r.cond.kappa * r.unit > runtime::kRstFormTolerance ? " > " : " <= ") << runtime::kRstFormTolerance;
  if (r.form == runtime::RstForm::delta) o << "; step D = 2^" << r.cond.delta_exp;
  o << ")";
  return o.str();
}

// The pieces of one runtime::Rst's C: rst_files_n() puts them in NAME.h and NAME.c; the 2DOF
// Smith predictor's structure (smith_rst_files) holds two of them, the law and the model.
struct RstParts {
  std::string what, api_lines, states;  // for the comment block
  std::string types, fields, decls;     // the header's coefficient type, state members, declarations
  std::string coeffs_init;              // the initializer of NAME_COEFFS
  std::string body;                     // the definitions (before Api::named())
  std::string realization;
  bool delta = false;                   // the delta form (its check() also reads the state)
};

// reset_to: also NAME_reset_to(s, u0, r0, y0), runtime::Rst::reset(u0, r0, y0).
template <class T, int N>
RstParts rst_parts_n(const RstRuntimeParams& spec, const Api& api, bool reset_to) {
  const runtime::RstParams<N> p = rst_params_n<N>(spec);
  const auto k = derived<runtime::RstCoeffs<T, N>>(p);
  Emitter E = api.E;
  const std::string Ty = api.Ty, Nm = api.name, S = api.state(), Gt = api.gain_type(), N1 = std::to_string(N + 1);
  const bool fl = !E.fixed();
  const bool delta = k.form == runtime::RstForm::delta;
  const std::string realization = rst_realization_text(rst_realization<T, N>(p));
  // Q31: the shifts of the coefficients in force are literals of the code (as Pid2's; the
  // delta step in force never changes, retune keeps it)
  std::string shifts[4];
  if constexpr (std::is_same_v<T, runtime::Q31>) {
    const std::pair<const char*, const runtime::Q31Gain*> arrays[] = {{"t", k.t}, {"ms", k.ms}, {"mao", k.mao}, {"g", k.g}};
    for (int a = 0; a < 4; ++a)
      for (int j = 0; j <= N; ++j) {
        E.fix_shift("s->k." + std::string(arrays[a].first) + "[" + std::to_string(j) + "]", arrays[a].second[j]);
        shifts[a] += (j ? ", " : "") + std::to_string(31 - arrays[a].second[j].shift);
      }
    if (delta) E.fix_shift("s->k.dl", k.dl);
  }
  const std::string what = "RST of order " + std::to_string(N) + "; anti-windup " +
      (spec.anti_windup ? (spec.Ao.empty() ? "observer form, Ao = z^N" : "observer form, given Ao") : "off") +
      "; realization " + realization;
  const std::string api_lines =
      " * " + Nm + "_retune(&s, &k, u_a) swaps in new coefficients at a sample boundary, bumplessly at\n"
      " * rest (runtime::Rst::apply_staged); " + Nm + "_set_limits(&s, lo, hi) sets new limits (0: done,\n"
      " * -1: refused).  The design's coefficients are " + Nm + "_COEFFS." +
      (fl ? std::string()
          : "\n * Q31: every gain's shift is a constant of this code (" + Nm + "_COEFFS's); " + Nm + "_retune refuses a\n"
            " * set in which a non-zero gain has another shift (regenerate for gains of other binades).");
  const std::string types =
      std::string(delta ? "/* runtime::RstCoeffs, delta form: v = t[0] r + ms[0] y + p[0]; update, e_w = u_a - v:\n"
               "   p[j-1] += dl p[j] + t[j] r + ms[j] y + mao[j] v + g[j] e_w (j = 1..N, p[N] = 0) */\n"
             : "/* runtime::RstCoeffs: v = t[0] r + ms[0] y + p[0]; update: p[j-1] = p[j] + t[j] r + ms[j] y\n"
               "   + mao[j] v + g[j] u_a (j = 1..N, p[N] = 0) */\n") +
      "typedef struct {\n" + members(Gt, {"t[" + N1 + "]", "ms[" + N1 + "]", "mao[" + N1 + "]", "g[" + N1 + "]"}) +
      members(Ty, {"u_min", "u_max"}) +
      (delta ? "  " + Gt + " dl;  /* the delta step D = 2^k */\n  " + Gt + " idl; /* 1/D */\n" : std::string()) +
      "} " + Nm + "_coeffs;\n\n";
  const std::string fields = "  " + Nm + "_coeffs k; /* the coefficients in force */\n  " + Ty + " p[" + N1 +
                             (delta ? "]; /* the delta form's states x_1..x_N; p[N] stays 0 */\n  "
                                    : "]; /* partial sums; p[N] stays 0 */\n  ") + Ty + " r;\n  " + Ty + " y;\n  " + Ty +
                             " v;\n  int fault;\n";
  const std::string decls = "extern const " + Nm + "_coeffs " + Nm + "_COEFFS;\n\n" + basic_decls(api) +
                            "void " + Nm + "_reset(" + S + "* s);\n" +
                            (reset_to ? "void " + Nm + "_reset_to(" + S + "* s, " + Ty + " u0, " + Ty + " r0, " + Ty + " y0);\n"
                                      : std::string()) +
                            "int " + Nm + "_retune(" + S + "* s, const " + Nm + "_coeffs* k, " + Ty + " u_applied);\n"
                            "int " + Nm + "_set_limits(" + S + "* s, " + Ty + " u_min, " + Ty + " u_max);\n";
  std::ostringstream c;
  // R, S, T as designed, for the reader
  c << "/* R = {";
  for (int i = 0; i <= N; ++i) c << (i ? ", " : "") << c_double_literal(p.R[i]);
  c << "}\n   S = {";
  for (int i = 0; i <= N; ++i) c << (i ? ", " : "") << c_double_literal(p.S[i]);
  c << "}\n   T = {";
  for (int i = 0; i <= N; ++i) c << (i ? ", " : "") << c_double_literal(p.T[i]);
  c << "}  (descending powers of z) */\n";
  const auto list = [&](const auto* a) {
    std::string s = "{";
    for (int j = 0; j <= N; ++j) s += (j ? ", " : "") + E.gain(a[j]);  // index 0 of mao and g: 0
    return s + "}";
  };
  const std::string coeffs_init = "{\n  " + list(k.t) + ",\n  " + list(k.ms) + ",\n  " + list(k.mao) + ",\n  " +
                                  list(k.g) + ",\n  " + E.value(k.u_min) + ", " + E.value(k.u_max) +
                                  (delta ? ",\n  " + E.gain(k.dl) + ", " + E.gain(k.idl) : std::string()) + "\n}";
  c << "const " << Nm << "_coeffs " << Nm << "_COEFFS = " << coeffs_init << ";\n\n";
  c << "void " << Nm << "_reset(" << S << "* s) {\n  int i;\n  for (i = 0; i <= " << N << "; ++i) {\n    s->p[i] = "
    << E.zero() << ";\n  }\n  s->r = " << E.zero() << ";\n  s->y = " << E.zero() << ";\n  s->v = " << E.zero()
    << ";\n  s->fault = 0;\n}\n\n";
  if (reset_to) {
    // runtime::Rst::reset(u0, r0, y0): the states at rest (delta: every increment zero; the
    // coefficient form: update()'s sums at constant inputs)
    const auto K = [](const char* a, int j) { return std::string("s->k.") + a + "[" + std::to_string(j) + "]"; };
    c << "void " << Nm << "_reset_to(" << S << "* s, " << Ty << " u0, " << Ty << " r0, " << Ty << " y0) {\n  const " << Ty
      << " ua = clamp_value(u0, s->k.u_min, s->k.u_max);\n  " << Nm << "_reset(s);\n  s->r = r0;\n  s->y = y0;\n  s->v = u0;\n";
    if (delta) {
      c << "  const " << Ty << " ew = " << E.sub("ua", "u0") << ";\n";
      for (int j = 1; j < N; ++j)
        c << "  s->p[" << j << "] = "
          << E.neg(E.mul("s->k.idl", E.add(E.add(E.add(E.mul(K("t", j), "r0"), E.mul(K("ms", j), "y0")), E.mul(K("mao", j), "u0")),
                                            E.mul(K("g", j), "ew"))))
          << ";\n";
      if (N > 0) c << "  s->p[0] = " << E.sub("u0", E.add(E.mul(K("t", 0), "r0"), E.mul(K("ms", 0), "y0"))) << ";\n";
      if (N <= 1) c << "  (void)ew;\n";
    } else {
      for (int j = N; j >= 1; --j)
        c << "  s->p[" << j - 1 << "] = "
          << E.add(E.add(E.add(j < N ? E.add("s->p[" + std::to_string(j) + "]", E.mul(K("t", j), "r0")) : E.mul(K("t", j), "r0"),
                               E.mul(K("ms", j), "y0")),
                         E.mul(K("mao", j), "u0")),
                   E.mul(K("g", j), "ua"))
          << ";\n";
      if (N == 0) c << "  (void)ua;\n";
    }
    c << "}\n\n";
  }
  c << api.init() << "  s->k = " << Nm << "_COEFFS;\n  " << Nm << "_reset(s);\n}\n\n";
  c << api.compute() << "  " << Ty << " v;\n  " << Ty << " u;\n";
  if (fl) {
    c << "  v = " << E.add(E.add(E.mul("s->k.t[0]", "r"), E.mul("s->k.ms[0]", "y")), "s->p[0]") << ";\n"
      << "  if ((isnormal(v) == 0) && (isfinite(v) == 0)) {\n    s->fault = 1;\n    s->p[0] = " << E.nan() << ";\n    s->r = "
      << E.nan() << ";\n    u = clamp_value(s->v, s->k.u_min, s->k.u_max);\n  } else {\n"
      << "    if (isnormal(v) == 0) {\n      v = " << E.zero() << "; /* below the normal range */\n    }\n"
      << "    s->r = r;\n    s->y = y;\n    s->v = v;\n    u = clamp_value(v, s->k.u_min, s->k.u_max);\n  }\n";
  } else {
    c << "  if (s->fault != 0) {\n    u = clamp_value(s->v, s->k.u_min, s->k.u_max);\n  } else {\n"
      << "    v = " << E.add(E.add(E.mul("s->k.t[0]", "r"), E.mul("s->k.ms[0]", "y")), "s->p[0]") << ";\n"
      << "    s->r = r;\n    s->y = y;\n    s->v = v;\n    u = clamp_value(v, s->k.u_min, s->k.u_max);\n  }\n";
  }
  c << "  return u;\n}\n\n";
  c << api.update();
  if (delta && N > 0) c << "  const " << Ty << " ew = " << E.sub("u_applied", "s->v") << ";\n";
  for (int j = 1; j <= N && delta; ++j) {
    // runtime::Rst::update_delta(): x_j += the increment (no dl x_{N+1} at j = N)
    const std::string J = std::to_string(j), x = "s->p[" + std::to_string(j - 1) + "]";
    const std::string tr = E.mul("s->k.t[" + J + "]", "s->r");
    c << "  " << x << " = "
      << E.add(x, E.add(E.add(E.add(j < N ? E.add(E.mul("s->k.dl", "s->p[" + J + "]"), tr) : tr,
                                          E.mul("s->k.ms[" + J + "]", "s->y")),
                                    E.mul("s->k.mao[" + J + "]", "s->v")),
                              E.mul("s->k.g[" + J + "]", "ew")))
      << ";\n";
  }
  for (int j = 1; j <= N && !delta; ++j) {
    // runtime::Rst::update(): the last partial sum (j = N) does not add p[N] = 0
    const std::string J = std::to_string(j);
    const std::string tr = E.mul("s->k.t[" + J + "]", "s->r");
    c << "  s->p[" << j - 1 << "] = "
      << E.add(E.add(E.add(j < N ? E.add("s->p[" + J + "]", tr) : tr, E.mul("s->k.ms[" + J + "]", "s->y")),
                     E.mul("s->k.mao[" + J + "]", "s->v")), E.mul("s->k.g[" + J + "]", "u_applied"))
      << ";\n";
  }
  if (N == 0) c << "  (void)s;\n  (void)u_applied;\n";
  c << "}\n\n";
  // retune: check, then the correction of runtime apply_staged(u_applied)
  // the delta form's check also reads the state: the step D in force must stay
  c << "static int check(" << (delta ? "const " + S + "* s, " : std::string()) << "const " << Nm << "_coeffs* k) {\n";
  if (!fl)  // the shifts of the code, which a retuned set must keep (MISRA 8.9: at block scope)
    c << "  static const int32_t SH_T[" << N1 << "] = {" << shifts[0] << "};\n  static const int32_t SH_MS[" << N1
      << "] = {" << shifts[1] << "};\n  static const int32_t SH_MAO[" << N1 << "] = {" << shifts[2]
      << "};\n  static const int32_t SH_G[" << N1 << "] = {" << shifts[3] << "};\n";
  c << "  int ok = 1;\n  int j;\n  for (j = 0; j <= " << N
    << "; ++j) {\n";
  if (fl)
    c << "    if ((isfinite(k->t[j]) == 0) || (isfinite(k->ms[j]) == 0) || (isfinite(k->mao[j]) == 0) || "
         "(isfinite(k->g[j]) == 0)) {\n      ok = 0;\n    }\n";
  else  // a zero gain's product is 0 at every shift in [1, 62]
    c << "    if ((k->t[j].sh < 1) || (k->t[j].sh > 62) || (k->ms[j].sh < 1) || (k->ms[j].sh > 62) ||\n"
         "        (k->mao[j].sh < 1) || (k->mao[j].sh > 62) || (k->g[j].sh < 1) || (k->g[j].sh > 62) ||\n"
         "        ((k->t[j].m != 0) && (k->t[j].sh != SH_T[j])) || ((k->ms[j].m != 0) && (k->ms[j].sh != SH_MS[j])) ||\n"
         "        ((k->mao[j].m != 0) && (k->mao[j].sh != SH_MAO[j])) || ((k->g[j].m != 0) && (k->g[j].sh != SH_G[j])) ||\n"
         "        (k->t[j].m == INT32_MIN) || (k->ms[j].m == INT32_MIN) || (k->mao[j].m == INT32_MIN) || (k->g[j].m == INT32_MIN)) {\n"
         "      ok = 0;\n    }\n";
  c << "  }\n  if (!(k->u_min < k->u_max)) {\n    ok = 0;\n  }\n";
  if (delta)  // runtime::Rst::stage(): the delta step in force stays
    c << (fl ? "  if (!(k->dl == s->k.dl)) {\n" : "  if ((k->dl.m != s->k.dl.m) || (k->dl.sh != s->k.dl.sh)) {\n")
      << "    ok = 0;\n  }\n";
  c << "  return ok;\n}\n\n";
  c << "int " << Nm << "_retune(" << S << "* s, const " << Nm << "_coeffs* k, " << Ty << " u_applied) {\n  int done = -1;\n"
    << "  if (check(" << (delta ? "s, " : "") << "k) != 0) {\n";
  if (N > 0 && delta) {
    // runtime::Rst::apply_delta_correction(): x_{j+1} += (q_j - q_j')/D, x_1 keeps v
    const auto d = [&](const char* a, const std::string& x, const std::string& i) {
      return E.sub(E.mul(std::string("s->k.") + a + "[" + i + "]", x), E.mul(std::string("k->") + a + "[" + i + "]", x));
    };
    c << "    if (" << Nm << "_fault(s) == 0) {\n      const " << Ty << " ew = " << E.sub("u_applied", "s->v") << ";\n";
    if (N > 1)
      c << "      int j;\n      for (j = 1; j < " << N << "; ++j) {\n        const " << Ty << " d = "
        << E.add(E.add(d("t", "s->r", "j"), d("ms", "s->y", "j")), E.add(d("mao", "s->v", "j"), d("g", "ew", "j")))
        << ";\n        s->p[j] = " << E.add("s->p[j]", E.mul("s->k.idl", "d")) << ";\n      }\n";
    else
      c << "      (void)ew;\n";
    c << "      s->p[0] = " << E.add("s->p[0]", E.add(d("t", "s->r", "0"), d("ms", "s->y", "0"))) << ";\n    }\n";
  } else if (N > 0) {
    const auto d = [&](const char* a, const char* x) {
      return E.sub(E.mul(std::string("k->") + a + "[i]", x), E.mul(std::string("s->k.") + a + "[i]", x));
    };
    c << "    if (" << Nm << "_fault(s) == 0) {\n      " << Ty << " acc = " << E.zero() << ";\n      int i;\n"
      << "      for (i = " << N << "; i >= 1; --i) {\n        acc = "
      << E.add("acc", E.add(E.add(E.add(d("t", "s->r"), d("ms", "s->y")), d("mao", "s->v")), d("g", "u_applied"))) << ";\n"
      << "        s->p[i - 1] = " << E.add("s->p[i - 1]", "acc") << ";\n      }\n    }\n";
  } else {
    c << "    (void)u_applied;\n";
  }
  c << "    s->k = *k;\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << "int " << Nm << "_set_limits(" << S << "* s, " << Ty << " u_min, " << Ty << " u_max) {\n  int done = -1;\n"
    << "  if (u_min < u_max) {\n    s->k.u_min = u_min;\n    s->k.u_max = u_max;\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << api.fault(fl ? "s->p[0]" : "");
  return {what, api_lines,
          "r, y in units of y_full_scale; p[] (the partial sums or delta\n"
          " * states), v and u_min, u_max in units of u_full_scale; the gains t, ms from y units to\n"
          " * u units, mao, g (and dl, idl) dimensionless.",
          types, fields, decls, coeffs_init, c.str(), realization, delta};
}

template <class T, int N>
CFiles rst_files_n(const RstRuntimeParams& spec, const Api& api, const COrigin& origin) {
  const RstParts r = rst_parts_n<T, N>(spec, api, false);
  const std::string comment = comment_block(api.name, noted(origin, r.what, spec.u_min, spec.u_max),
                                            "RST, R u = T r - S y (runtime::Rst)", api.E.ctype(), spec.Ts, spec.y_full_scale,
                                            spec.u_full_scale, r.api_lines, r.states);
  return {header_text(api, comment, r.types, r.fields, r.decls), api.source(comment, r.body), r.realization};
}

// ---- switching PI --------------------------------------------------------------------------
// runtime::SwitchingPi (runtime/switching_pi.hpp): compute() picks the band of eq 14, applies
// the band-switch rule, u = G1 e + gamma G2 y; update() integrates both, G1 with anti-windup
// (clamping instead of back-calculation in an outer band under BandSwitch::restart).
template <class T>
CFiles switching_pi_files(const runtime::SwitchingPiParams& p, const Api& api, const COrigin& origin) {
  const bool restart = p.band_switch == runtime::BandSwitch::restart;
  const auto k = derived<runtime::SwitchingPiCoeffs<T>>(p);
  Emitter E = api.E;
  const std::string Ty = api.Ty, Gt = api.gain_type(), S = api.state();
  const std::string& name = api.name;
  const bool fl = !E.fixed();
  const bool back_calc = p.anti_windup == runtime::AntiWindup::back_calculation;
  static constexpr const char* kGains[] = {"k1", "b1", "k2", "b2", "ar"};
  if constexpr (std::is_same_v<T, runtime::Q31>) {
    // Q31: every gain at its design shift, in force (s->k) and offered to retune (k), as Pid2's
    const runtime::Q31Gain g[] = {k.k1, k.b1, k.k2, k.b2, k.ar};
    for (int i = 0; i < 5; ++i) {
      E.fix_shift(std::string("s->k.") + kGains[i], g[i]);
      E.fix_shift(std::string("k->") + kGains[i], g[i]);
    }
  }
  std::ostringstream what;
  what << "SwitchingPi G1 = " << p.delta << " + " << p.mu << "/s, G2 = " << p.delta1 << " + " << p.mu1
       << "/s, bands gamma1 = " << p.gamma1 << ", gamma2 = " << p.gamma2 << "; band switch "
       << (restart ? "restart" : "bumpless") << "; " << twodof::to_string(p.method) << "; anti-windup "
       << anti_windup_name(p.anti_windup) << (restart && back_calc ? " (clamping in the outer bands)" : "");
  const std::string api_lines =
      " * " + name + "_band(&s) is the band of the last compute: 1, 0 or -1.  " + name + "_init(&s) starts\n"
      " * from rest; " + name + "_reset(&s) and " + name + "_reset_to(&s, u0, r0, y0) (a loop at rest at r0, y0\n"
      " * with output u0) restart it; " + name + "_retune(&s, &k) swaps in new coefficients, bumplessly (G1's\n"
      " * integral absorbs the change of the direct terms), and " + name + "_set_limits(&s, lo, hi) new limits\n"
      " * (0: done, -1: refused).  The design's coefficients are " + name + "_COEFFS; the band-switch rule and\n"
      " * the anti-windup are those of this code." +
      (fl ? std::string()
          : "\n * Q31: every gain's shift is a constant of this code (" + name + "_COEFFS's); " + name + "_retune refuses a\n"
            " * set in which a non-zero gain has another shift (regenerate for gains of other binades).");
  const std::string comment = comment_block(name, noted(origin, what.str(), p.u_min, p.u_max),
      "error-judgment switching 2DOF PI, u = G1 (r - y) + gamma G2 y (runtime::SwitchingPi)", E.ctype(), p.Ts,
      p.y_full_scale, p.u_full_scale, api_lines,
      "e, sy (gamma y) in units of y_full_scale; x1, x2, v, u in units of u_full_scale.");
  const std::string types =
      "/* runtime::SwitchingPiCoeffs: v = k1 e + x1 + (k2 gamma y + x2); update: x1 += b1 e (+ ar (u_a - v)\n"
      "   with back-calculation), x2 += b2 gamma y; the bands gamma1 > 0 > gamma2; the limits */\n"
      "typedef struct {\n" + members(Gt, {"k1", "b1", "k2", "b2", "ar"}) +
      members(Ty, {"gamma1", "gamma2", "u_min", "u_max"}) + "} " + name + "_coeffs;\n\n";
  const std::string fields = "  " + name + "_coeffs k; /* the coefficients in force */\n  " + Ty +
                             " x1; /* G1's integral */\n  " + Ty + " x2; /* G2's integral (of gamma y) */\n  " +
                             Ty + " e;\n  " + Ty + " sy; /* gamma y */\n  " + Ty + " v;\n  " + Ty + " u;\n"
                             "  int gamma; /* band of the last compute: 1, 0, -1 */\n  int started;\n  int fault;\n";
  const std::string decls = "extern const " + name + "_coeffs " + name + "_COEFFS;\n\n" + basic_decls(api) +
                            "int " + name + "_band(const " + S + "* s);\n"
                            "void " + name + "_reset(" + S + "* s);\n"
                            "void " + name + "_reset_to(" + S + "* s, " + Ty + " u0, " + Ty + " r0, " + Ty + " y0);\n"
                            "int " + name + "_retune(" + S + "* s, const " + name + "_coeffs* k);\n"
                            "int " + name + "_set_limits(" + S + "* s, " + Ty + " u_min, " + Ty + " u_max);\n";
  // eq 14 (runtime band(), band_signal()): g and sy from e and y, as compute and reset_to use them
  const auto band_lines = [&](const std::string& e, const std::string& y, const std::string& in) {
    return in + "if (" + e + " > s->k.gamma1) { /* eq 14 */\n" + in + "  g = 1;\n" + in + "} else if (" + e +
           " <= s->k.gamma2) {\n" + in + "  g = -1;\n" + in + "} else {\n" + in + "  g = 0;\n" + in + "}\n" + in +
           "if (g > 0) {\n" + in + "  sy = " + y + ";\n" + in + "} else if (g < 0) {\n" + in + "  sy = " + E.neg(y) +
           ";\n" + in + "} else {\n" + in + "  sy = " + E.zero() + ";\n" + in + "}\n";
  };
  std::ostringstream c;
  c << "const " << name << "_coeffs " << name << "_COEFFS = {\n  " << E.gain(k.k1) << ", " << E.gain(k.b1) << ", "
    << E.gain(k.k2) << ", " << E.gain(k.b2) << ", " << E.gain(k.ar) << ",\n  " << E.value(k.gamma1) << ", "
    << E.value(k.gamma2) << ", " << E.value(k.u_min) << ", " << E.value(k.u_max) << "\n};\n\n";
  // reset, reset_to, init
  c << "void " << name << "_reset(" << S << "* s) {\n  s->x1 = " << E.zero() << ";\n  s->x2 = " << E.zero()
    << ";\n  s->e = " << E.zero() << ";\n  s->sy = " << E.zero() << ";\n  s->v = " << E.zero()
    << ";\n  s->u = clamp_value(" << E.zero() << ", s->k.u_min, s->k.u_max);\n  s->gamma = 0;\n  s->started = 0;\n"
    << "  s->fault = 0;\n}\n\n";
  c << "void " << name << "_reset_to(" << S << "* s, " << Ty << " u0, " << Ty << " r0, " << Ty << " y0) {\n  " << Ty
    << " e;\n  " << Ty << " sy;\n  int g;\n  " << name << "_reset(s);\n  e = " << E.sub("r0", "y0") << ";\n"
    << band_lines("e", "y0", "  ")
    << "  s->x1 = " << E.sub("u0", E.add(E.mul("s->k.k1", "e"), E.add(E.mul("s->k.k2", "sy"), "s->x2"))) << ";\n"
    << "  s->e = e;\n  s->sy = sy;\n  s->gamma = g;\n  s->v = u0;\n  s->u = clamp_value(u0, s->k.u_min, s->k.u_max);\n"
    << "  s->started = 1;\n}\n\n";
  c << api.init() << "  s->k = " << name << "_COEFFS;\n  " << name << "_reset(s);\n}\n\n";
  // compute (one exit): a faulted controller holds its output
  c << api.compute() << "  " << Ty << " e;\n  " << Ty << " sy;\n  " << Ty << " v;\n  int g;\n  if (s->fault == 0) {\n"
    << "    e = " << E.sub("r", "y") << ";\n" << band_lines("e", "y", "    ")
    << "    if ((g != s->gamma) && (s->started != 0)) {\n"
    << (restart ? "      s->x2 = " + E.zero() + "; /* restart: G2 starts afresh */\n"
                : "      s->x1 = " + E.add("s->x1", E.sub(E.mul("s->k.k2", "s->sy"), E.mul("s->k.k2", "sy"))) +
                      "; /* bumpless: v(new band) = v(old band) */\n")
    << "    }\n"
    << "    v = " << E.add(E.add(E.mul("s->k.k1", "e"), "s->x1"), E.add(E.mul("s->k.k2", "sy"), "s->x2")) << ";\n";
  if (fl) c << "    if (isfinite(v) == 0) {\n      s->fault = 1;\n    } else {\n";
  const std::string in = fl ? "      " : "    ";
  c << in << "s->u = clamp_value(v, s->k.u_min, s->k.u_max);\n" << in << "s->e = e;\n" << in << "s->sy = sy;\n" << in
    << "s->gamma = g;\n" << in << "s->v = v;\n" << in << "s->started = 1;\n" << (fl ? "    }\n" : "")
    << "  }\n  return s->u;\n}\n\n";
  // update (one exit)
  c << api.update() << "  " << Ty << " inc;\n  if (" << (fl ? "(s->fault == 0) && (isfinite(u_applied) != 0)" : "s->fault == 0")
    << ") {\n    inc = " << E.mul("s->k.b1", "s->e") << ";\n";
  if (restart && back_calc) {
    // an outer band's gap u - v is the intended kick: clamp there, back-calculate in the middle
    c << "    if (s->gamma != 0) {\n"
      << integrate_lines(E, runtime::AntiWindup::clamping, "s->x1", "inc", "s->k.ar", "u_applied", "s->v", "      ")
      << "    } else {\n"
      << integrate_lines(E, p.anti_windup, "s->x1", "inc", "s->k.ar", "u_applied", "s->v", "      ") << "    }\n";
  } else {
    c << integrate_lines(E, p.anti_windup, "s->x1", "inc", "s->k.ar", "u_applied", "s->v", "    ");
  }
  c << "    s->x2 = " << E.add("s->x2", E.mul("s->k.b2", "s->sy")) << ";\n";
  if (fl) c << "    if ((isfinite(s->x1) == 0) || (isfinite(s->x2) == 0)) {\n      s->fault = 1;\n    }\n";
  c << "  }";
  if (fl) c << " else if (s->fault == 0) {\n    s->fault = 1; /* a non-finite applied value */\n  } else {\n"
               "    /* faulted: the states hold */\n  }";
  // Q31 tests no finiteness, so without back-calculation the applied value goes unused
  if (!fl && !back_calc) c << "\n  (void)u_applied;";
  c << "\n}\n\n";
  // retune (runtime check(), retune_coeffs()), set_limits
  c << "static int check(const " << name << "_coeffs* k) {\n  int ok = 1;\n";
  for (const char* g : kGains)
    c << "  if (" << gain_refused(E, std::string("k->") + g) << ") {\n    ok = 0;\n  }\n";
  c << "  if (" << (fl ? "(isfinite(k->gamma1) == 0) || " : "") << "!(k->gamma1 > " << E.zero() << ")) {\n    ok = 0;\n  }\n"
    << "  if (" << (fl ? "(isfinite(k->gamma2) == 0) || " : "") << "!(k->gamma2 < " << E.zero() << ")) {\n    ok = 0;\n  }\n"
    << "  if (!(k->u_min < k->u_max)) {\n    ok = 0;\n  }\n  return ok;\n}\n\n";
  c << "int " << name << "_retune(" << S << "* s, const " << name << "_coeffs* k) {\n  int done = -1;\n"
    << "  if (check(k) != 0) {\n    s->x1 = "
    << E.add("s->x1", E.sub(E.add(E.mul("s->k.k1", "s->e"), E.mul("s->k.k2", "s->sy")),
                            E.add(E.mul("k->k1", "s->e"), E.mul("k->k2", "s->sy"))))
    << ";\n    s->k = *k;\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << "int " << name << "_set_limits(" << S << "* s, " << Ty << " u_min, " << Ty << " u_max) {\n  int done = -1;\n"
    << "  if (u_min < u_max) {\n    s->k.u_min = u_min;\n    s->k.u_max = u_max;\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << api.fault("") << "\nint " << name << "_band(const " << S << "* s) {\n  return s->gamma;\n}\n";
  return {header_text(api, comment, types, fields, decls), api.source(comment, c.str()), {}};
}

// ---- Smith predictor -----------------------------------------------------------------------


// runtime::Smith (runtime/smith.hpp): compute() stores e at the ring's head (the 2DOF
// predictor: y and r) and sums the non-zero u taps (-F on the past v with anti-windup, else on
// the applied u; then H on the applied u), r taps (GT, 2DOF only) and e taps (G; on y and
// negated for the 2DOF predictor) in the runtime's order; update() stores the applied u and
// the unsaturated v.  Ring capacity: a power of two above the largest lag (index = (head -
// lag) & mask).  The tap values live in the state (s->k, NAME_COEFFS the design's), the lags
// in the code: NAME_retune swaps values (runtime retune(), no state correction), reset_to
// fills the rings (runtime reset(u0, r0, y0)).
template <class T>
CFiles smith_files(const SmithRuntimeParams& sp, const Api& api, const COrigin& origin) {
  using tr = runtime::scalar_traits<T>;
  int max_lag = 0;
  const std::unique_ptr<detail::SmithParamsMax> rp = detail::smith_params(sp, max_lag);
  const bool two = rp->nGT > 0;  // as runtime::Smith: GT on r and -G on y, else G on e
  // validation exactly as the runtime's (its status names the field)
  require(std::make_unique<runtime::Smith<T, kSmithMaxTaps, kSmithMaxLag + 1>>(*rp)->status());
  int cap = 2;
  while (cap <= max_lag) cap *= 2;
  Emitter E = api.E;
  const std::string Ty = api.Ty, Gt = api.gain_type(), S = api.state();
  const std::string& name = api.name;
  const bool fl = !E.fixed();
  const std::string CAP = std::to_string(cap), MASK = std::to_string(cap - 1);
  // the full scales are Q31's (runtime::Smith::derive)
  const double ks = E.fixed() ? sp.y_full_scale / sp.u_full_scale : 1.0;
  const double us = E.fixed() ? sp.u_full_scale : 1.0;
  // the non-zero taps in the runtime's order, k[j] of the coefficients; the lags are the code's
  std::ostringstream sum, tap_notes, shifts;
  std::vector<std::string> gains;
  const auto taps = [&](const std::vector<runtime::SmithTap>& v, double sign, double scale, const char* ring,
                        const char* list) {
    for (const runtime::SmithTap& t : v) {
      if (t.coef == 0.0) continue;  // the runtime keeps the non-zero taps only
      bool ok = true;
      const auto g = tr::gain_from_double(sign * t.coef * scale, ok);
      const std::string j = std::to_string(gains.size()), kj = "s->k.k[" + j + "]";
      if constexpr (std::is_same_v<T, runtime::Q31>) {
        E.fix_shift(kj, g);
        shifts << (gains.empty() ? "" : ", ") << 31 - g.shift;
      }
      gains.push_back(E.gain(g));
      tap_notes << "   k[" << j << "]: " << list << " tap " << c_double_literal(t.coef) << " on " << ring << "(k-" << t.lag
                << ")" << (sign < 0 ? ", negated" : "") << "\n";
      sum << "    v = " << E.add("v", E.mul(kj, std::string("s->") + ring + "h[(s->head + " + std::to_string(cap - t.lag) +
                                                ") & " + MASK + "]")) << ";\n";
    }
  };
  const char* xring = two ? "y" : "e";  // the ring under the G taps
  taps(sp.F, -1.0, 1.0, sp.anti_windup ? "v" : "u", "F");
  taps(sp.H, 1.0, 1.0, "u", "H");
  if (two) taps(sp.GT, 1.0, ks, "r", "GT");
  taps(sp.G, two ? -1.0 : 1.0, ks, xring, "G");
  if (gains.empty()) {  // no non-zero tap: v = 0; one zero gain keeps the array valid C
    bool ok = true;
    gains.push_back(E.gain(tr::gain_from_double(0.0, ok)));
    shifts << 31;
  }
  const std::string NK = std::to_string(gains.size());
  const T u_min = tr::from_double(sp.u_min / us), u_max = tr::from_double(sp.u_max / us);
  const std::string api_lines =
      " * " + name + "_init(&s) starts from rest; " + name + "_reset(&s) and " + name + "_reset_to(&s, u0, r0, y0) (the\n"
      " * rings hold a loop at rest at r0, y0 with output u0) restart it; " + name + "_retune(&s, &k) swaps in new\n"
      " * tap values (the lags are those of this code) and " + name + "_set_limits(&s, lo, hi) new limits, with no\n"
      " * state correction: the rings hold signals, so at rest a law with integral action continues from the\n"
      " * output (0: done, -1: refused).  The design's coefficients are " + name + "_COEFFS." +
      (fl ? std::string()
          : "\n * Q31: every tap's shift is a constant of this code (" + name + "_COEFFS's); " + name + "_retune refuses a\n"
            " * set in which a non-zero tap has another shift (regenerate for taps of other binades).");
  const std::string comment = comment_block(
      name, noted(origin, "Smith predictor tap form, ring capacity " + CAP + "; anti-windup " +
                              (sp.anti_windup ? "F on the past unsaturated v (Ao = z^d (A R + B S))" : "off (F on u_a)"),
                  sp.u_min, sp.u_max),
      two ? "2DOF Smith predictor, v = -F.vF + H.uH + GT.r - G.y (runtime::Smith)"
          : "Smith predictor, v = -F.vF + H.uH + G.e (runtime::Smith)",
      E.ctype(), sp.Ts, sp.y_full_scale, sp.u_full_scale, api_lines,
      two ? "the rings yh, rh in units of y_full_scale; uh, vh, v, u in units of u_full_scale."
          : "the ring eh in units of y_full_scale; uh, vh, v, u in units of u_full_scale.");
  const std::string types = "/* the non-zero taps in the runtime's order, v = sum k[j] x(k - lag j), and the limits:\n" +
                            tap_notes.str() + "*/\ntypedef struct {\n  " + Gt + " k[" + NK + "];\n" +
                            members(Ty, {"u_min", "u_max"}) + "} " + name + "_coeffs;\n\n";
  const std::string fields =
      "  " + name + "_coeffs k; /* the coefficients in force */\n  " + Ty + " uh[" + CAP +
      "]; /* applied u, u(k-L) at (head - L) & " + MASK + " */\n  " + Ty + " vh[" + CAP +
      "]; /* unsaturated v, likewise */\n  " + Ty +
      (two ? " yh[" + CAP + "]; /* y, y(k-L) likewise */\n  " + Ty + " rh[" + CAP + "]; /* r, r(k-L) likewise */\n"
           : " eh[" + CAP + "]; /* e = r - y, e(k-L) likewise */\n") +
      "  int head;\n  " + Ty + " v;\n  " + Ty + " u;\n  int fault;\n";
  const std::string decls = "extern const " + name + "_coeffs " + name + "_COEFFS;\n\n" + basic_decls(api) +
                            "void " + name + "_reset(" + S + "* s);\n"
                            "void " + name + "_reset_to(" + S + "* s, " + Ty + " u0, " + Ty + " r0, " + Ty + " y0);\n"
                            "int " + name + "_retune(" + S + "* s, const " + name + "_coeffs* k);\n"
                            "int " + name + "_set_limits(" + S + "* s, " + Ty + " u_min, " + Ty + " u_max);\n";
  std::ostringstream c;
  c << "const " << name << "_coeffs " << name << "_COEFFS = {\n  {";
  for (std::size_t i = 0; i < gains.size(); ++i) c << (i ? (i % 6 ? ", " : ",\n   ") : "") << gains[i];
  c << "},\n  " << E.value(u_min) << ", " << E.value(u_max) << "\n};\n\n";
  // reset and reset_to (runtime fill()): the rings, the held output
  const auto fill_rings = [&](const std::string& ua, const std::string& v0, const std::string& x0, const std::string& r0,
                        const std::string& u) {
    return "  for (i = 0; i < " + CAP + "; ++i) {\n    s->uh[i] = " + ua + ";\n    s->vh[i] = " + v0 + ";\n    s->" + xring +
           "h[i] = " + x0 + ";\n" + (two ? "    s->rh[i] = " + r0 + ";\n" : "") + "  }\n  s->head = 0;\n  s->v = " + v0 +
           ";\n  s->u = " + u + ";\n  s->fault = 0;\n";
  };
  const std::string z = E.zero();
  c << "void " << name << "_reset(" << S << "* s) {\n  int i;\n"
    << fill_rings(z, z, z, z, "clamp_value(" + z + ", s->k.u_min, s->k.u_max)") << "}\n\n";
  c << "void " << name << "_reset_to(" << S << "* s, " << Ty << " u0, " << Ty << " r0, " << Ty << " y0) {\n  int i;\n"
    << "  const " << Ty << " ua = clamp_value(u0, s->k.u_min, s->k.u_max);\n"
    << (two ? "" : "  const " + std::string(Ty) + " e0 = " + E.sub("r0", "y0") + ";\n")
    << fill_rings("ua", "u0", two ? "y0" : "e0", "r0", "ua") << "}\n\n";
  c << api.init() << "  s->k = " << name << "_COEFFS;\n  " << name << "_reset(s);\n}\n\n";
  // compute (one exit): a faulted controller holds its output
  c << api.compute() << "  " << Ty << " v;\n  if (s->fault == 0) {\n"
    << (two ? "    s->yh[s->head] = y;\n    s->rh[s->head] = r;\n" : "    s->eh[s->head] = " + E.sub("r", "y") + ";\n")
    << "    v = " << z << ";\n" << sum.str();
  if (fl)
    c << "    if ((isnormal(v) == 0) && (isfinite(v) == 0)) {\n      s->fault = 1;\n    } else {\n"
      << "      if (isnormal(v) == 0) {\n        v = " << z << "; /* below the normal range */\n      }\n";
  const std::string in = fl ? "      " : "    ";
  c << in << "s->v = v;\n" << in << "s->u = clamp_value(v, s->k.u_min, s->k.u_max);\n" << (fl ? "    }\n" : "")
    << "  }\n  return s->u;\n}\n\n";
  // update (one exit)
  c << api.update() << "  if (" << (fl ? "(s->fault == 0) && (isfinite(u_applied) != 0)" : "s->fault == 0")
    << ") {\n    s->uh[s->head] = u_applied;\n    s->vh[s->head] = s->v;\n    s->head = (s->head + 1) & " << MASK
    << ";\n  }";
  if (fl) c << " else if (s->fault == 0) {\n    s->fault = 1; /* a non-finite applied value */\n  } else {\n"
               "    /* faulted: the states hold */\n  }";
  c << "\n}\n\n";
  // retune (runtime retune(): validated, swapped, the rings untouched), set_limits
  c << "static int check(const " << name << "_coeffs* k) {\n";
  if (!fl)  // the shifts of the code, which a retuned set must keep (MISRA 8.9: at block scope)
    c << "  static const int32_t SH[" << NK << "] = {" << shifts.str() << "};\n";
  c << "  int ok = 1;\n  int j;\n  for (j = 0; j < " << NK << "; ++j) {\n";
  if (fl)
    c << "    if (isfinite(k->k[j]) == 0) {\n      ok = 0;\n    }\n";
  else  // a zero tap's product is 0 at every shift in [1, 62]
    c << "    if ((k->k[j].sh < 1) || (k->k[j].sh > 62) || (k->k[j].m == INT32_MIN) ||\n"
         "        ((k->k[j].m != 0) && (k->k[j].sh != SH[j]))) {\n      ok = 0;\n    }\n";
  c << "  }\n  if (!(k->u_min < k->u_max)) {\n    ok = 0;\n  }\n  return ok;\n}\n\n";
  c << "int " << name << "_retune(" << S << "* s, const " << name << "_coeffs* k) {\n  int done = -1;\n"
    << "  if (check(k) != 0) {\n    s->k = *k;\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << "int " << name << "_set_limits(" << S << "* s, " << Ty << " u_min, " << Ty << " u_max) {\n  int done = -1;\n"
    << "  if (u_min < u_max) {\n    s->k.u_min = u_min;\n    s->k.u_max = u_max;\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << api.fault("");
  return {header_text(api, comment, types, fields, decls), api.source(comment, c.str()), {}};
}

// ---- the 2DOF Smith predictor in its own structure ------------------------------------------
// runtime::SmithRst (runtime/smith_rst.hpp): two runtime::Rst blocks emitted as by rst_parts_n
// -- NAME_law (R u = T r - S y_c) and NAME_model (R = A, T = z B, S = 0: ym_{k+1} from u_k) --
// a ring of the model's output (capacity a power of two above d, index (head - d) & mask; the
// outputs do not depend on the capacity) and y_c = y + (ym_k - ym_{k-d}).  The blocks keep their
// own coefficients in force (s->law.k, s->model.k); s->k holds the set of NAME_COEFFS or the last
// NAME_retune (its dc, d and the model to compare with).

template <class T>
CFiles smith_rst_files(const SmithRstRuntimeParams& sp, const Api& api, const COrigin& origin) {
  using tr = runtime::scalar_traits<T>;
  const int nA = static_cast<int>(sp.A.size()) - 1;
  if (nA < 1) throw std::invalid_argument("A: the model needs degree 1 or more");
  if (sp.B.size() != sp.A.size())
    throw std::invalid_argument("B: give as many coefficients as A (B[0] = 0: the model is strictly proper)");
  if (sp.d > kSmithMaxLag) throw std::invalid_argument("d: exceeds codegen's limit of " + std::to_string(kSmithMaxLag));
  int cap = 2;
  while (cap <= sp.d) cap *= 2;
  require(runtime::smith_rst_detail::check_structure(sp.A.data(), sp.B.data(), nA, sp.d, cap, sp.Ts));
  const SmithRstBlocks blocks = smith_rst_blocks(sp);
  const RstRuntimeParams& law = blocks.law;
  if (law.R.empty() || law.R[0] == 0.0) throw std::invalid_argument("R: leading coefficient must be non-zero");
  const Api la(api, "law"), ma(api, "model");
  const RstParts L = with_rst_order(static_cast<int>(law.R.size()) - 1, [&](auto n) {
    return rst_parts_n<T, decltype(n)::value>(law, la, true);
  });
  const RstRuntimeParams& model = blocks.model;
  const RstParts M = with_rst_order(nA, [&](auto n) {
    constexpr int N = decltype(n)::value;
    runtime::RstCoeffs<T, N> k;  // validated first, the fields named as the model's (runtime derive())
    require(runtime::smith_rst_detail::model_status(runtime::derive<T, N>(rst_params_n<N>(model), k)));
    return rst_parts_n<T, N>(model, ma, true);
  });
  bool ok = true;
  const double ks = tr::is_fixed ? sp.u_full_scale / sp.y_full_scale : 1.0;
  const auto dc = tr::gain_from_double(runtime::smith_rst_detail::model_dc(sp.A.data(), sp.B.data(), nA) * ks, ok);
  if (!ok) throw std::invalid_argument("B: the model's DC gain B(1)/A(1) is out of the scalar type's range (rescale)");
  Emitter E = api.E;
  if constexpr (std::is_same_v<T, runtime::Q31>) { E.fix_shift("s->k.dc", dc); E.fix_shift("k->dc", dc); }
  const std::string Ty = api.Ty, Gt = api.gain_type(), S = api.state(), Nm = api.name, z = E.zero();
  const bool fl = !E.fixed();
  const std::string CAP = std::to_string(cap), MASK = std::to_string(cap - 1);
  const std::string what = "2DOF Smith predictor in its own structure, delay d = " + std::to_string(sp.d) +
                           " samples (ring capacity " + CAP + "); the law: " + L.what + "; the model: " + M.what;
  const std::string api_lines =
      " * " + Nm + "_init(&s) starts from rest; " + Nm + "_reset(&s) and " + Nm + "_reset_to(&s, u0, r0, y0) (the model\n"
      " * and the ring at the rest of the applied u0, the law at rest at r0, y0, u0) restart it; " + Nm + "_retune(&s, &k)\n"
      " * swaps in a new set at a sample boundary (the law bumplessly at rest, runtime::Rst::apply_staged; a changed\n"
      " * model restarts at the rest of the last applied u, so y_c = y) and " + Nm + "_set_limits(&s, lo, hi) new limits\n"
      " * (0: done, -1: refused).  The design's coefficients are " + Nm + "_COEFFS; the blocks " + Nm + "_law_* and\n"
      " * " + Nm + "_model_* are runtime::Rst's C (their own API)." +
      (fl ? std::string()
          : "\n * Q31: every gain's shift is a constant of this code; " + Nm + "_retune refuses a set with a non-zero gain\n"
            " * at another shift, or a model of another realization or delta step (regenerate).");
  const std::string states =
      "r, y, y_c, the model's output ym, the ring ymh and the model's states\n"
      " * (model.p[], model.v) in units of y_full_scale; u, ua, the law's states (law.p[], law.v) and the model's input\n"
      " * model.r in units of u_full_scale; the law's gains t, ms from y to u units, the model's t (B) and dc from u to\n"
      " * y units, the rest dimensionless.";
  const std::string comment = comment_block(
      Nm, noted(origin, what, sp.u_min, sp.u_max),
      "2DOF Smith predictor, ym = D1 u_a, y_c = y + ym(k) - ym(k-d), R u = T r - S y_c (runtime::SmithRst)", E.ctype(),
      sp.Ts, sp.y_full_scale, sp.u_full_scale, api_lines, states);
  const std::string types = "/* the law, runtime::Rst on (r, y_c) */\n" + L.types + "typedef struct {\n" + L.fields + "} " +
                            la.state() + ";\n\n/* the model D1 = B/A, runtime::Rst with R = A, T = z B, S = 0 */\n" +
                            M.types + "typedef struct {\n" + M.fields + "} " + ma.state() +
                            ";\n\ntypedef struct {\n  " + la.name + "_coeffs law;\n  " + ma.name + "_coeffs model;\n  " + Gt +
                            " dc; /* D1(1) = B(1)/A(1), from u to y units (0 with an integrator) */\n  int d;  /* the "
                            "delay in samples, 0 <= d < " + CAP + " */\n} " + Nm + "_coeffs;\n\n";
  const std::string fields = "  " + Nm + "_coeffs k; /* the set in force (the law's limits: law.k) */\n  " + la.state() +
                             " law;\n  " + ma.state() + " model;\n  " + Ty + " ymh[" + CAP +
                             "]; /* model outputs, ym(k-L) at (head - L) & " + MASK + " */\n  " + Ty +
                             " ym; /* ym(k), for the next compute */\n  " + Ty + " ua; /* the last applied u */\n  int head;\n";
  const std::string decls = L.decls + "\n" + M.decls + "\nextern const " + Nm + "_coeffs " + Nm + "_COEFFS;\n\n" +
                            basic_decls(api) + "void " + Nm + "_reset(" + S + "* s);\nvoid " + Nm + "_reset_to(" + S +
                            "* s, " + Ty + " u0, " + Ty + " r0, " + Ty + " y0);\nint " + Nm + "_retune(" + S +
                            "* s, const " + Nm + "_coeffs* k);\nint " + Nm + "_set_limits(" + S + "* s, " + Ty + " u_min, " +
                            Ty + " u_max);\n";
  std::ostringstream c;
  c << "const " << Nm << "_coeffs " << Nm << "_COEFFS = {\n  " << L.coeffs_init << ",\n  " << M.coeffs_init << ",\n  "
    << E.gain(dc) << ",\n  " << sp.d << "\n};\n\n";
  // runtime SmithRst::rest_model(): the model and the ring at the rest of ua, ym = D1(1) ua
  c << "static void " << Nm << "_rest_model(" << S << "* s, " << Ty << " ua) {\n  const " << Ty << " ym0 = "
    << E.mul("s->k.dc", "ua") << ";\n  int i;\n  " << ma.name << "_reset_to(&s->model, ym0, ua, " << z
    << ");\n  for (i = 0; i < " << CAP << "; ++i) {\n    s->ymh[i] = ym0;\n  }\n  s->ym = ym0;\n  s->ua = ua;\n"
    << "  s->head = 0;\n}\n\n";
  c << "void " << Nm << "_reset(" << S << "* s) {\n  " << la.name << "_reset(&s->law);\n  " << Nm << "_rest_model(s, " << z
    << ");\n}\n\n";
  c << "void " << Nm << "_reset_to(" << S << "* s, " << Ty << " u0, " << Ty << " r0, " << Ty << " y0) {\n  " << la.name
    << "_reset_to(&s->law, u0, r0, y0);\n  " << Nm << "_rest_model(s, clamp_value(u0, s->law.k.u_min, s->law.k.u_max));\n}\n\n";
  c << api.init() << "  s->k = " << Nm << "_COEFFS;\n  s->law.k = s->k.law;\n  s->model.k = s->k.model;\n  " << Nm
    << "_reset(s);\n}\n\n";
  c << api.compute() << "  " << Ty << " yc;\n  s->ymh[s->head] = s->ym;\n  yc = "
    << E.add("y", E.sub("s->ym", "s->ymh[(s->head + " + CAP + " - s->k.d) & " + MASK + "]")) << ";\n  return "
    << la.name << "_compute(&s->law, r, yc);\n}\n\n";
  c << api.update() << "  " << la.name << "_update(&s->law, u_applied);\n  s->ua = u_applied;\n  s->ym = " << ma.name
    << "_compute(&s->model, u_applied, " << z << ");\n  " << ma.name << "_update(&s->model, s->ym);\n  s->head = (s->head + 1) & "
    << MASK << ";\n}\n\n";
  // (no call on the right of ||: MISRA C:2012 13.5)
  c << "int " << Nm << "_fault(const " << S << "* s) {\n  int f = " << la.name << "_fault(&s->law);\n  if (" << ma.name
    << "_fault(&s->model) != 0) {\n    f = 1;\n  }\n  return f;\n}\n\n";
  // runtime SmithRst::same_model(): t, ms, mao (and the delta step) and dc
  const int n1 = nA + 1;
  const auto differs = [&](const std::string& a, const std::string& b) {
    return fl ? "(" + a + " != " + b + ")" : "((" + a + ".m != " + b + ".m) || (" + a + ".sh != " + b + ".sh))";
  };
  // (no conditional operator assigned to an int: MISRA C:2012 10.6)
  c << "static int " << Nm << "_same_model(const " << Nm << "_coeffs* a, const " << Nm << "_coeffs* b) {\n  int same = 1;\n"
    << "  int j;\n  if (" << (differs("a->dc", "b->dc") + (M.delta ? " || " + differs("a->model.dl", "b->model.dl") : std::string()))
    << ") {\n    same = 0;\n  }\n  for (j = 0; j < " << n1 << "; ++j) {\n    if (" << differs("a->model.t[j]", "b->model.t[j]")
    << " || " << differs("a->model.ms[j]", "b->model.ms[j]") << " || " << differs("a->model.mao[j]", "b->model.mao[j]")
    << ") {\n      same = 0;\n    }\n  }\n  return same;\n}\n\n";
  c << "int " << Nm << "_retune(" << S << "* s, const " << Nm << "_coeffs* k) {\n  int done = -1;\n  int ok = 0;\n  int changed = 0;\n  if ((k->d >= 0) && (k->d < "
    << CAP << ")) {\n    ok = 1;\n  }\n  if (" << gain_refused(E, "k->dc") << ") {\n    ok = 0;\n  }\n  if (" << ma.name << "_check("
    << (M.delta ? "&s->model, " : "") << "&k->model) == 0) {\n    ok = 0;\n  }\n  if (" << la.name << "_check("
    << (L.delta ? "&s->law, " : "") << "&k->law) == 0) {\n    ok = 0;\n  }\n  if (ok != 0) {\n"
    << "    if (" << Nm << "_same_model(k, &s->k) == 0) {\n      changed = 1;\n    }\n    (void)" << la.name
    << "_retune(&s->law, &k->law, s->ua);\n    s->k = *k;\n    if (changed != 0) {\n      s->model.k = k->model;\n      "
    << Nm << "_rest_model(s, s->ua);\n    }\n    done = 0;\n  }\n  return done;\n}\n\n";
  c << "int " << Nm << "_set_limits(" << S << "* s, " << Ty << " u_min, " << Ty << " u_max) {\n  return " << la.name
    << "_set_limits(&s->law, u_min, u_max);\n}\n";
  const std::string body = la.named(L.body) + ma.named(M.body) + api.named(c.str());
  // the model's limits are infinite (HUGE_VAL in NAME_COEFFS): the header brings math.h
  std::string header = header_text(api, comment, types, fields, decls);
  if (fl) header.replace(header.find("#include <stdint.h>\n"), 20, "#include <math.h>\n#include <stdint.h>\n");
  return {header, api.source_named(comment, body),
          "the law " + L.realization + "; the model " + M.realization};
}

void check_name(const std::string& name) {
  if (!is_c_identifier(name))
    throw std::invalid_argument("name: must be a C identifier ([A-Za-z_][A-Za-z0-9_]*), got \"" + name + "\"");
}

// f(T{}, api) for the scalar type T of `type`, after checking the name.
template <class F>
CFiles for_type(CType type, const std::string& name, F&& f) {
  check_name(name);
  const Api api(type, name);
  switch (type) {
    case CType::f64: return f(double{}, api);
    case CType::f32: return f(float{}, api);
    case CType::q31: return f(runtime::Q31{}, api);
  }
  throw std::invalid_argument("type: unknown");
}

}  // namespace

CFiles generate_c(const runtime::Pid2Params& p, CType type, const std::string& name, const COrigin& origin) {
  return for_type(type, name, [&](auto t, const Api& api) { return pid2_files<decltype(t)>(p, api, origin); });
}

CFiles generate_c(const RstRuntimeParams& p, CType type, const std::string& name, const COrigin& origin) {
  return for_type(type, name, [&](auto t, const Api& api) {
    if (p.R.empty()) throw std::invalid_argument("R: must not be empty");
    if (p.R[0] == 0.0) throw std::invalid_argument("R: leading coefficient must be non-zero");
    return with_rst_order(static_cast<int>(p.R.size()) - 1,
                          [&](auto n) { return rst_files_n<decltype(t), decltype(n)::value>(p, api, origin); });
  });
}

CFiles generate_c(const runtime::SwitchingPiParams& p, CType type, const std::string& name,
                  const COrigin& origin) {
  return for_type(type, name, [&](auto t, const Api& api) { return switching_pi_files<decltype(t)>(p, api, origin); });
}

CFiles generate_c(const SmithRuntimeParams& p, CType type, const std::string& name, const COrigin& origin) {
  return for_type(type, name, [&](auto t, const Api& api) { return smith_files<decltype(t)>(p, api, origin); });
}

CFiles generate_c(const SmithRstRuntimeParams& p, CType type, const std::string& name, const COrigin& origin) {
  return for_type(type, name, [&](auto t, const Api& api) { return smith_rst_files<decltype(t)>(p, api, origin); });
}

RstRuntimeParams rst_runtime_params(const Rst& K) {
  RstRuntimeParams s;
  s.R = K.R.coeffs();
  s.S = K.S.coeffs();
  s.T = K.T.coeffs();
  s.Ts = K.Ts;
  return s;
}

RstRuntimeParams rst_runtime_params(const SmithPredictor& P) {
  RstRuntimeParams s = rst_runtime_params(P.equivalent_rst());
  s.Ao = P.observer().coeffs();  // the tap form's anti-windup (control/smith.hpp observer())
  return s;
}

SmithRstBlocks smith_rst_blocks(const SmithRstRuntimeParams& sp) {
  SmithRstBlocks b;
  RstRuntimeParams& law = b.law;
  law.R = sp.R; law.S = sp.S; law.T = sp.T; law.Ao = sp.Ao; law.Ts = sp.Ts;
  law.u_min = sp.u_min; law.u_max = sp.u_max; law.y_full_scale = sp.y_full_scale; law.u_full_scale = sp.u_full_scale;
  law.anti_windup = sp.anti_windup; law.form = sp.form;
  RstRuntimeParams& m = b.model;  // runtime smith_rst_detail::model_params(), for vectors
  m.R = sp.A;
  if (!sp.B.empty()) m.T.assign(sp.B.begin() + 1, sp.B.end());  // z B: ym_{k+1} = (z B/A) u_k
  m.T.push_back(0.0);
  m.S = {0.0};
  m.Ts = sp.Ts;
  m.y_full_scale = sp.u_full_scale;  // its input is u, its output ym (y units)
  m.u_full_scale = sp.y_full_scale;
  m.anti_windup = false;
  m.form = sp.model_form;
  return b;
}

SmithRstRuntimeParams smith_rst_runtime_params(const SmithPredictor& P) {
  SmithRstRuntimeParams s;
  s.A = P.A.coeffs();
  s.B.assign(P.A.coeffs().size() - P.B.coeffs().size(), 0.0);  // padded: B[0] = 0
  s.B.insert(s.B.end(), P.B.coeffs().begin(), P.B.coeffs().end());
  s.d = P.d;
  s.R = P.R.coeffs();
  s.S = P.S.coeffs();
  s.T = P.reference_filter().coeffs();
  s.Ts = P.Ts;
  return s;
}

SmithRuntimeParams smith_runtime_params(const SmithPredictor& P) {
  const SmithTaps t = smith_taps(P);
  SmithRuntimeParams s;
  // the non-zero taps in order, as sim/ gives them to runtime::Smith
  const auto keep = [](const std::vector<double>& v, int lag0, std::vector<runtime::SmithTap>& out) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i] != 0.0) out.push_back({lag0 + static_cast<int>(i), v[i]});
  };
  keep(t.F, t.F_lag, s.F);
  keep(t.H, t.H_lag, s.H);
  keep(t.G, t.G_lag, s.G);
  keep(t.GT, t.GT_lag, s.GT);  // empty for the 1DOF predictor
  s.Ts = P.Ts;
  return s;
}

}  // namespace twodof::codegen
