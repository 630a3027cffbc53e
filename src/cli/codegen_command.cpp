// src/cli/codegen_command.cpp -- `twodof codegen SPEC --lang c --type double|float|q31 --out DIR`
// (issue 3 item 6): DIR/<name>.h and DIR/<name>.c from a [controller] table (form "pid2" with
// Kp, Ki, Kd, Tf, b, c; form "rst" with R, S, T; form "switching-pi" with delta, mu, delta1,
// mu1, gamma1, gamma2) or from [design] (run through find_method(); a continuous Pid2 is
// sampled with [simulation] Ts and discretization; every designed controller takes its limits
// u_min/u_max from [simulation], as `twodof simulate` does; the optional [codegen] table gives
// name, y_full_scale and u_full_scale).  Pid2, Rst, the switching PI (pmsm-cascade) and the 1DOF
// Smith predictor (smith with inner = "bilinear") are emitted; a 2DOF Smith predictor is emitted
// in its own structure (runtime::SmithRst: the model D1 and the RST law on y_c) in every type.
// Errors name the SPEC field, exit status 2 (app.cpp); nothing half-written: both files are
// generated first, then written by report::write_output_files (each atomically, never over a
// file twodof did not write).
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "commands.hpp"
#include "design_runner.hpp"
#include "plant_spec.hpp"
#include "simulate_command.hpp"
#include "spec_fields.hpp"
#include "twodof/codegen/c_codegen.hpp"
#include "twodof/codegen/q31_scaling.hpp"
#include "twodof/control/switching_pi.hpp"
#include "twodof/control/verdict.hpp"
#include "twodof/lti/discretize.hpp"
#include "twodof/report/output_folder.hpp"

namespace twodof::cli {
namespace {

// The one vocabulary (runtime/discretization.hpp); matched is c2d's only.
runtime::Discretization discretization(const std::string& m, const std::string& where) {
  if (m != "matched") {
    try {
      return method_from_string(m);
    } catch (const std::invalid_argument&) {
    }
  }
  throw SpecError(where, "must be tustin, forward, backward or zoh, got \"" + m + "\"");
}

runtime::AntiWindup anti_windup(const std::string& m, const std::string& where) {
  if (m == "back-calculation") return runtime::AntiWindup::back_calculation;
  if (m == "clamping") return runtime::AntiWindup::clamping;
  if (m == "none") return runtime::AntiWindup::none;
  throw SpecError(where, "must be back-calculation, clamping or none, got \"" + m + "\"");
}

// Limits, scales and the sampling of a continuous Pid2, from table t (named where).
struct Sampling {
  double Ts = 0.0;
  runtime::Discretization method = runtime::Discretization::tustin;
  double u_min = -HUGE_VAL, u_max = HUGE_VAL;
};

Sampling read_sampling(const toml::table& t, const std::string& where, bool ts_required) {
  Sampling s;
  if (ts_required || optional_number(t, "Ts", where)) s.Ts = positive_number(t, "Ts", where);
  if (const auto m = optional_string(t, "discretization", where))
    s.method = discretization(*m, field_name(where, "discretization"));
  s.u_min = number_or(t, "u_min", where, -HUGE_VAL);
  s.u_max = number_or(t, "u_max", where, HUGE_VAL);
  if (!(s.u_min < s.u_max)) throw SpecError(field_name(where, "u_max"), "must be greater than u_min");
  return s;
}

runtime::Pid2Params pid2_params(const Pid2& C, const Sampling& s) {
  runtime::Pid2Params p;
  p.Kp = C.Kp; p.Ki = C.Ki; p.Kd = C.Kd; p.Tf = C.Tf; p.b = C.b; p.c = C.c;
  p.Ts = s.Ts; p.method = s.method; p.u_min = s.u_min; p.u_max = s.u_max;
  // anti-windup on (back-calculation) whenever limits are given; without limits it is inert
  p.anti_windup = runtime::AntiWindup::back_calculation;
  return p;
}

struct Generated {
  std::string name;
  codegen::CFiles files;
  std::vector<std::string> warnings;  ///< the verdict's, printed once the files are written
};

}  // namespace

SpecError codegen_design_error(const std::string& what) {
  for (const std::string key : {"y_full_scale", "u_full_scale", "u_min", "u_max"}) {
    if (what.rfind(key + ": ", 0) != 0) continue;
    // the runtime names the full scales bare; a design's are set in [codegen]
    const std::string problem =
        std::regex_replace(what.substr(key.size() + 2), std::regex("\\b[uy]_full_scale\\b"), "codegen.$&");
    return SpecError(field_name(key.find("full_scale") != std::string::npos ? "codegen" : "simulation", key), problem);
  }
  return SpecError("design", what);
}

namespace {

template <class F>
auto as_spec_error(const std::string& where, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (where == "design") throw codegen_design_error(what);
    // a given controller's Q31 full scales are [controller]'s keys
    for (const char* fs : {"y_full_scale: ", "u_full_scale: "})
      if (where == "controller" && what.rfind(fs, 0) == 0)
        throw SpecError(field_name(where, std::string(fs, std::strlen(fs) - 2)), what.substr(std::strlen(fs)));
    throw SpecError(where, what);
  }
}

/// Code for a loop that will not be stable is refused (control/verdict.hpp: the loop as the
/// code will run it), unless asked for; returns the verdict's warnings.
std::vector<std::string> refuse_unstable(const Verdict& v, const std::string& where, bool allow_unstable) {
  if (!v.result.stable && !allow_unstable) {
    std::string why = v.warnings.empty() ? std::string("the closed loop is unstable") : v.warnings.front();
    if (why.rfind("unstable: ", 0) == 0) why = why.substr(10);
    throw SpecError(where, "unstable on [plant]: " + why + "; no code written (--allow-unstable emits it anyway)");
  }
  return v.warnings;
}

/// A controller given by its coefficients is judged on the SPEC's [plant] when there is one
/// (sampled at the table's Ts with its discretization, as the generated code runs); without
/// a plant there is nothing to judge it on, and the warning says so.
std::vector<std::string> judge_given(const std::optional<PlantSpec>& plant, const AnyController& C,
                                     const toml::table& t, const std::string& where, double Ts,
                                     bool allow_unstable) {
  if (!plant) return {"no [plant]: the loop of this [controller] is not judged (no stability, Ms or margins)"};
  VerdictOptions o;
  o.Ts = Ts;
  if (const auto m = optional_string(t, "discretization", where)) o.discretization = method_from_string(*m);
  const Verdict v = as_spec_error(where, [&] { return verdict(C, plant->G, o); });
  return refuse_unstable(v, where, allow_unstable);
}

/// Q31 full scales of a controller (issue 15 sec. 3; Pid2Params, RstRuntimeParams,
/// SwitchingPiParams or SmithRuntimeParams) from its loop run in double (ts, at p.Ts): every
/// signal and internal state's peak (codegen/q31_scaling.hpp).  Full scales that table t (where:
/// [codegen] of a design, [controller] of a given one) does not give are computed; given ones
/// are kept, refused (one line, naming the key) when they cannot hold a peak and warned about
/// without the margin.  The origin's notes say what was computed.
template <class Params>
void scale_loop_q31(Params& p, const sim::TimeSeries& ts, const toml::table& t, const std::string& where,
                    codegen::COrigin& origin, std::vector<std::string>& warnings) {
  const bool gy = t.contains("y_full_scale"), gu = t.contains("u_full_scale");
  const double y_given = gy ? positive_number(t, "y_full_scale", where) : 0.0;
  const codegen::Q31Scaling need =
      as_spec_error(where, [&] { return codegen::q31_scaling(p, ts.r, ts.y, ts.u, y_given); });
  p.y_full_scale = gy ? y_given : need.y_full_scale;
  p.u_full_scale = gu ? positive_number(t, "u_full_scale", where) : need.u_full_scale;
  const codegen::Q31ScaleCheck c = codegen::check_full_scales(need, p.y_full_scale, p.u_full_scale);
  // a limit beyond the full scale: the other field that can fix it (a design's limits are
  // [simulation]'s)
  const bool limit = need.u_peak_of == "u_min" || need.u_peak_of == "u_max";
  if (c.refused && c.field == "u_full_scale" && limit)
    throw SpecError(field_name(where, c.field), c.problem + ", or bring " +
                                                    field_name(where == "codegen" ? "simulation" : where, need.u_peak_of) +
                                                    " inside it");
  if (c.refused) throw SpecError(field_name(where, c.field), c.problem);
  if (!c.field.empty()) warnings.push_back(field_name(where, c.field) + ": " + c.problem);
  origin.notes += (origin.notes.empty() ? "" : "; ") + codegen::scaling_note(need, gy, gu);
}

Generated from_controller_table(const toml::table& spec, const toml::table& t, codegen::CType type,
                                bool allow_unstable) {
  const std::string where = "controller";
  reject_unknown_keys(t, {"form", "name", "Kp", "Ki", "Kd", "Tf", "b", "c", "R", "S", "T", "Ao", "Ts",
                          "discretization", "u_min", "u_max", "Tt", "rate_max", "anti_windup",
                          "y_full_scale", "u_full_scale", "delta", "mu", "delta1", "mu1", "gamma1",
                          "gamma2", "band_switch"}, where);
  Generated g;
  g.name = optional_string(t, "name", where).value_or("controller");
  if (!codegen::is_c_identifier(g.name))
    throw SpecError("controller.name", "must be a C identifier ([A-Za-z_][A-Za-z0-9_]*), got \"" + g.name + "\"");
  const std::string form = required_string(t, "form", where);
  const Sampling s = read_sampling(t, where, true);
  const double ys = positive_number(t, "y_full_scale", where, 1.0);
  const double us = positive_number(t, "u_full_scale", where, 1.0);
  codegen::COrigin origin;
  origin.method = "given in [controller] (form = \"" + form + "\")";
  // loaded once: the origin comment and the verdict (an identified plant is fitted once)
  std::optional<PlantSpec> plant;
  if (const toml::table* pt = optional_table(spec, "plant", "")) {
    plant = load_plant(*pt);
    origin.plant = plant->G.str();
  }
  // Q31 on a [plant]: the loop at the table's sampling and limits, [simulation]'s signals
  const auto table_loop = [&](const AnyController& C) {
    DesignOutcome given;
    given.controller = C;
    toml::table st;  // [simulation], sampled at the table's Ts
    if (const toml::table* x = optional_table(spec, "simulation", "")) st = *x;
    st.insert_or_assign("Ts", s.Ts);
    SimulationSpec ss = load_simulation(&st, given);
    ss.scenario.Ts = s.Ts; ss.scenario.u_min = s.u_min; ss.scenario.u_max = s.u_max;
    if (const auto m = optional_string(t, "discretization", where)) ss.scenario.discretization = method_from_string(*m);
    return as_spec_error("simulation", [&] { return sim::simulate(simulation_plant(*plant), *given.controller, ss.scenario); });
  };
  const auto reject = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys)
      if (t.contains(k)) throw SpecError(field_name(where, k), "not a field of form \"" + form + "\"");
  };
  const std::initializer_list<const char*> switching_keys = {"delta", "mu", "delta1", "mu1", "gamma1", "gamma2", "band_switch"};
  if (form == "pid2") {
    reject({"R", "S", "T", "Ao"});
    reject(switching_keys);
    Pid2 C;
    C.Kp = required_number(t, "Kp", where);
    C.Ki = number_or(t, "Ki", where, 0.0);
    C.Kd = number_or(t, "Kd", where, 0.0);
    C.Tf = number_or(t, "Tf", where, 0.0);
    C.b = number_or(t, "b", where, 1.0);
    C.c = number_or(t, "c", where, 1.0);
    g.warnings = judge_given(plant, C, t, where, s.Ts, allow_unstable);
    runtime::Pid2Params p = pid2_params(C, s);
    p.Tt = positive_number(t, "Tt", where, 0.0, true);
    p.rate_max = positive_number(t, "rate_max", where, HUGE_VAL);
    if (const auto aw = optional_string(t, "anti_windup", where))
      p.anti_windup = anti_windup(*aw, field_name(where, "anti_windup"));
    p.y_full_scale = ys; p.u_full_scale = us;
    if (type == codegen::CType::q31 && plant) scale_loop_q31(p, table_loop(AnyController{C}), t, where, origin, g.warnings);
    g.files = as_spec_error(where, [&] { return codegen::generate_c(p, type, g.name, origin); });
  } else if (form == "rst") {
    reject({"Kp", "Ki", "Kd", "Tf", "b", "c", "Tt", "rate_max", "discretization"});
    reject(switching_keys);
    codegen::RstRuntimeParams r;
    r.R = required_number_array(t, "R", where);
    r.S = required_number_array(t, "S", where);
    r.T = required_number_array(t, "T", where);
    r.Ao = optional_number_array(t, "Ao", where).value_or(std::vector<double>{});
    r.Ts = s.Ts; r.u_min = s.u_min; r.u_max = s.u_max;
    const Rst K = as_spec_error(where, [&] { return rst(Polynomial(r.R), Polynomial(r.S), Polynomial(r.T), r.Ts); });
    g.warnings = judge_given(plant, K, t, where, r.Ts, allow_unstable);
    r.y_full_scale = ys; r.u_full_scale = us;
    if (const auto aw = optional_string(t, "anti_windup", where)) {
      if (*aw != "observer" && *aw != "none")
        throw SpecError("controller.anti_windup", "must be observer or none for form \"rst\", got \"" + *aw + "\"");
      r.anti_windup = *aw == "observer";
    }
    // (sim/ runs the Rst with Ao = z^N: the same loop as the code's law until a given Ao or
    // anti_windup = "none" meets a limit; the code's law is replayed on that loop's signals)
    if (type == codegen::CType::q31 && plant)
      scale_loop_q31(r, table_loop(AnyController{K}), t, where, origin, g.warnings);
    g.files = as_spec_error(where, [&] { return codegen::generate_c(r, type, g.name, origin); });
  } else if (form == "switching-pi") {
    reject({"Kp", "Ki", "Kd", "Tf", "b", "c", "R", "S", "T", "Ao", "rate_max"});
    SwitchingPi C;
    C.delta = required_number(t, "delta", where);
    C.mu = required_number(t, "mu", where);
    C.delta1 = required_number(t, "delta1", where);
    C.mu1 = required_number(t, "mu1", where);
    C.gamma1 = required_number(t, "gamma1", where);
    C.gamma2 = required_number(t, "gamma2", where);
    C.Ts = s.Ts;
    if (const auto b = optional_band_switch(t, "band_switch", where)) C.band_switch = *b;
    g.warnings = judge_given(plant, C, t, where, s.Ts, allow_unstable);
    runtime::SwitchingPiParams p = runtime_params(C, s.u_min, s.u_max, s.method);
    p.Tt = positive_number(t, "Tt", where, 0.0, true);
    if (const auto aw = optional_string(t, "anti_windup", where))
      p.anti_windup = anti_windup(*aw, field_name(where, "anti_windup"));
    p.y_full_scale = ys; p.u_full_scale = us;
    if (type == codegen::CType::q31 && plant) scale_loop_q31(p, table_loop(AnyController{C}), t, where, origin, g.warnings);
    g.files = as_spec_error(where, [&] { return codegen::generate_c(p, type, g.name, origin); });
  } else {
    throw SpecError("controller.form", "must be pid2, rst or switching-pi, got \"" + form + "\"");
  }
  return g;
}

/// A designed controller's Q31 full scales (scale_loop_q31) from the loop of [simulation] (its
/// reference and disturbances) run in double.
template <class Params>
void scale_q31(Params& p, const DesignedSpec& d, const toml::table& ct, codegen::COrigin& origin,
               std::vector<std::string>& warnings) {
  const SimulationSpec ss = load_simulation(optional_table(d.spec, "simulation", ""), d.design);
  const sim::TimeSeries ts =
      as_spec_error("simulation", [&] { return sim::simulate(simulation_plant(d.plant), *d.design.controller, ss.scenario); });
  scale_loop_q31(p, ts, ct, "codegen", origin, warnings);
}

Generated from_design(const toml::table& spec, codegen::CType type, bool allow_unstable) {
  DesignedSpec d = run_design(spec);
  if (!d.design.controller)
    throw SpecError("design.method", "the method returns no controller to generate code for");
  // the loop as it will run, sampled at [simulation] Ts
  std::vector<std::string> warnings;
  if (d.verdict) warnings = refuse_unstable(*d.verdict, "design", allow_unstable);
  const toml::table* sim = optional_table(spec, "simulation", "");
  const toml::table empty;
  const Sampling s = read_sampling(sim ? *sim : empty, "simulation", false);
  // [codegen]: the file name and the Q31 full scales of a designed controller
  const toml::table* cg = optional_table(spec, "codegen", "");
  const toml::table& ct = cg ? *cg : empty;
  reject_unknown_keys(ct, {"name", "y_full_scale", "u_full_scale"}, "codegen");
  const double ys = positive_number(ct, "y_full_scale", "codegen", 1.0);
  const double us = positive_number(ct, "u_full_scale", "codegen", 1.0);
  Generated g;
  g.warnings = std::move(warnings);
  g.name = optional_string(ct, "name", "codegen").value_or("controller");
  if (!codegen::is_c_identifier(g.name))
    throw SpecError("codegen.name", "must be a C identifier ([A-Za-z_][A-Za-z0-9_]*), got \"" + g.name + "\"");
  codegen::COrigin origin;
  origin.method = d.design.json.contains("method") ? d.design.json["method"].get<std::string>() : "";
  if (!d.design.label.empty()) origin.method += " -- " + d.design.label;
  origin.plant = d.plant.G.str();
  const AnyController& C = *d.design.controller;
  if (const auto* pid = std::get_if<Pid2>(&C)) {
    if (!(s.Ts > 0.0)) throw SpecError("simulation.Ts", "missing (needed to sample the continuous design)");
    runtime::Pid2Params p = pid2_params(*pid, s);
    p.y_full_scale = ys; p.u_full_scale = us;
    if (type == codegen::CType::q31) scale_q31(p, d, ct, origin, g.warnings);
    g.files = as_spec_error("design", [&] { return codegen::generate_c(p, type, g.name, origin); });
  } else if (const auto* sw = std::get_if<SwitchingPi>(&C)) {
    runtime::SwitchingPiParams p = runtime_params(*sw, s.u_min, s.u_max, s.method);
    p.y_full_scale = ys; p.u_full_scale = us;
    if (type == codegen::CType::q31) scale_q31(p, d, ct, origin, g.warnings);
    g.files = as_spec_error("design", [&] { return codegen::generate_c(p, type, g.name, origin); });
  } else if (const auto* sm = std::get_if<SmithPredictor>(&C); sm && !sm->two_dof()) {
    codegen::SmithRuntimeParams p = codegen::smith_runtime_params(*sm);
    p.u_min = s.u_min; p.u_max = s.u_max; p.y_full_scale = ys; p.u_full_scale = us;
    if (type == codegen::CType::q31) scale_q31(p, d, ct, origin, g.warnings);
    g.files = as_spec_error("design", [&] { return codegen::generate_c(p, type, g.name, origin); });
  } else if (const auto* sm2 = std::get_if<SmithPredictor>(&C)) {
    // The 2DOF predictor in its own structure (runtime::SmithRst): the model D1 = B/A on the
    // applied u, a ring of its output, the law R u = T r - S y_c, in every type.  Its tap form
    // and its equivalent RST multiply the law by A (cond 4.0e8 for examples/001_smith_rst.toml:
    // float lost the signal, Q31 deviated by 5.9e-2 and 1.5e-2; docs/runtime.md).
    codegen::SmithRstRuntimeParams p = codegen::smith_rst_runtime_params(*sm2);
    p.u_min = s.u_min; p.u_max = s.u_max; p.y_full_scale = ys; p.u_full_scale = us;
    if (type == codegen::CType::q31) {
      // the model in the coefficient form: the delta form's terms carry 1/D^(j-1), which the
      // model's one full scale (y_full_scale) cannot hold
      p.model_form = runtime::RstForm::coefficient;
      scale_q31(p, d, ct, origin, g.warnings);
    }
    g.files = as_spec_error("design", [&] { return codegen::generate_c(p, type, g.name, origin); });
  } else {
    codegen::RstRuntimeParams r = codegen::rst_runtime_params(std::get<Rst>(C));
    r.u_min = s.u_min; r.u_max = s.u_max; r.y_full_scale = ys; r.u_full_scale = us;
    if (type == codegen::CType::q31) scale_q31(r, d, ct, origin, g.warnings);
    g.files = as_spec_error("design", [&] { return codegen::generate_c(r, type, g.name, origin); });
  }
  return g;
}

}  // namespace

std::vector<report::OutputFile> codegen_files(const toml::table& spec, const std::string& type_name,
                                              bool allow_unstable, std::vector<std::string>* warnings,
                                              std::string* realization) {
  codegen::CType type;
  try {
    type = codegen::ctype_from_string(type_name);
  } catch (const std::invalid_argument&) {
    throw SpecError("--type", "must be double, float or q31, got \"" + type_name + "\"");
  }
  const toml::table* ctl = optional_table(spec, "controller", "");
  Generated g;
  if (ctl) g = from_controller_table(spec, *ctl, type, allow_unstable);
  else if (spec.contains("design")) g = from_design(spec, type, allow_unstable);
  else throw SpecError("controller", "missing: give [controller] (form = \"pid2\", \"rst\" or \"switching-pi\") or [design]");
  if (warnings) *warnings = g.warnings;
  if (realization) *realization = g.files.realization;
  return {{g.name + ".h", g.files.header}, {g.name + ".c", g.files.source}};
}

int codegen_command(const CodegenArgs& a) {
  if (a.lang != "c") throw SpecError("--lang", "only c is supported, got \"" + a.lang + "\"");
  if (a.out.empty()) throw SpecError("--out", "missing");
  std::vector<std::string> warnings;
  std::string realization;
  report::write_output_files(
      a.out, codegen_files(load_spec_file(a.spec), a.type, a.allow_unstable, &warnings, &realization), a.overwrite);
  // an RST says which realization runtime::derive chose and why (runtime/rst.hpp)
  if (!realization.empty()) std::cout << "realization: " << realization << "\n";
  for (const std::string& w : warnings) std::cerr << "twodof: warning: " << w << "\n";
  return 0;
}

}  // namespace twodof::cli
