// src/cli/methods/auto.cpp -- method "auto": robustness-targeted 2DOF PID / PI for any plant
// (twodof/design/auto_tune.hpp).  [design] keys:
//   controller = "pid" | "pi" (default pid); Ms (default 1.4), Mt (default: Ms, or none with
//   focus = "disturbance"), pm [deg]; wc [rad/s]; focus = "balanced" | "disturbance" |
//   "reference"; N (default 10) or Tf [s]; noise_gain (ceiling on Kp + Kd/Tf); overshoot
//   (setpoint target [%], default 2); b, c (setpoint weights given instead of chosen for the
//   overshoot target); Ts [s] and discretization (the sampled loop as the
//   runtime runs it); tradeoff = true | false (the curve over Ms = 1.2 .. 2.0, default true).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "method_registry.hpp"
#include "spec_fields.hpp"
#include "twodof/design/auto_tune.hpp"

namespace twodof::cli {

namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json pid_json(const Pid2& C) {
  return {{"Kp", C.Kp}, {"Ki", C.Ki}, {"Kd", C.Kd}, {"Tf", C.Tf}, {"b", C.b}, {"c", C.c}};
}

json poly_json(const Polynomial& p) { return p.coeffs(); }

bool bool_field(const toml::table& t, const char* key, bool fallback) {
  const auto* node = t.get(key);
  if (!node) return fallback;
  if (!node->is_boolean()) throw SpecError(std::string("design.") + key, "must be true or false");
  return *node->value<bool>();
}

AutoSpec spec_fields(const toml::table& d) {
  AutoSpec s;
  const std::string c = optional_string(d, "controller", "design").value_or("pid");
  if (c == "pid") s.controller = AutoController::pid;
  else if (c == "pi") s.controller = AutoController::pi;
  else throw SpecError("design.controller", "must be \"pid\" or \"pi\", got \"" + c + "\"");
  const auto Ms = optional_number(d, "Ms", "design");
  const auto Mt = optional_number(d, "Mt", "design");
  const auto pm = optional_number(d, "pm", "design");
  const auto wc = optional_number(d, "wc", "design");
  s.Ms_given = Ms.has_value() || (!pm && !wc);
  if (Ms) {
    if (!(*Ms > 1.0)) throw SpecError("design.Ms", "must be > 1, got " + std::to_string(*Ms));
    s.Ms = *Ms;
  }
  if (Mt) {
    if (!(*Mt > 1.0)) throw SpecError("design.Mt", "must be > 1, got " + std::to_string(*Mt));
    s.Mt = *Mt;
  }
  if (pm) {
    if (!(*pm > 0.0 && *pm < 90.0))
      throw SpecError("design.pm", "must be in (0, 90) degrees, got " + std::to_string(*pm));
    s.pm_deg = *pm;
  }
  if (wc) s.wc = positive_number(d, "wc", "design");
  const std::string f = optional_string(d, "focus", "design").value_or("balanced");
  if (f == "balanced") s.focus = AutoFocus::balanced;
  else if (f == "disturbance") s.focus = AutoFocus::disturbance;
  else if (f == "reference") s.focus = AutoFocus::reference;
  else
    throw SpecError("design.focus",
                    "must be \"balanced\", \"disturbance\" or \"reference\", got \"" + f + "\"");
  if (d.contains("N") && d.contains("Tf"))
    throw SpecError("design.Tf", "give the derivative filter as N or as Tf, not both");
  s.N = positive_number(d, "N", "design", 10.0);
  if (d.contains("Tf")) s.Tf = positive_number(d, "Tf", "design");
  if (d.contains("noise_gain")) s.noise_gain = positive_number(d, "noise_gain", "design");
  s.overshoot = positive_number(d, "overshoot", "design", 2.0, true);
  for (const char* key : {"b", "c"})
    if (const auto w = optional_number(d, key, "design")) {
      if (!(std::isfinite(*w) && *w >= -3.0 && *w <= 3.0))
        throw SpecError(std::string("design.") + key, "must be a setpoint weight in [-3, 3], got " + std::to_string(*w));
      if (key[0] == 'c' && s.controller == AutoController::pi)
        throw SpecError("design.c", "a PI has no derivative weight (controller = \"pi\")");
      (key[0] == 'b' ? s.b : s.c) = *w;
    }
  s.Ts = positive_number(d, "Ts", "design", 0.0, true);
  if (const auto m = optional_string(d, "discretization", "design")) {
    if (*m == "tustin") s.discretization = Method::tustin;
    else if (*m == "forward") s.discretization = Method::forward;
    else if (*m == "backward") s.discretization = Method::backward;
    else if (*m == "zoh") s.discretization = Method::zoh;
    else
      throw SpecError("design.discretization",
                      "must be tustin, forward, backward or zoh, got \"" + *m + "\"");
  }
  if (s.Ts > 0.0 && s.wc && !(*s.wc < M_PI / s.Ts))
    throw SpecError("design.wc", "must be below the Nyquist frequency pi/Ts = " +
                                     std::to_string(M_PI / s.Ts) + " rad/s");
  return s;
}

/// The design layer's errors as SPEC errors on the field they name.
[[noreturn]] void rethrow_as_spec_error(const std::exception& e) {
  const std::string what = e.what();
  for (const char* key : {"Ms", "Mt", "pm", "wc", "noise_gain", "N", "Tf", "overshoot", "Ts",
                          "discretization"}) {
    const std::string k = key;
    if (what.rfind(k + ":", 0) == 0) throw SpecError("design." + k, what.substr(k.size() + 2));
  }
  if (what.rfind("plant:", 0) == 0) throw SpecError("plant", what.substr(7));
  throw SpecError("design", what);
}

json achieved_json(const AutoAchieved& a) {
  return {{"Ms", a.Ms},
          {"Mt", a.Mt},
          {"pm", number(a.pm_deg)},
          {"gm", number(a.gm)},
          {"wc", number(a.wc)},
          {"delay_margin", number(a.delay_margin)},
          {"bandwidth", number(a.bandwidth)},
          {"iae_load", a.iae_load},
          {"overshoot", a.overshoot},
          {"max_abs_u", a.max_abs_u},
          {"iae_setpoint", a.iae_setpoint}};
}

DesignOutcome design_auto(const toml::table& design, const PlantSpec& plant) {
  reject_unknown_keys(design,
                      {"method", "controller", "Ms", "Mt", "pm", "wc", "focus", "N", "Tf",
                       "noise_gain", "overshoot", "b", "c", "Ts", "discretization", "tradeoff"},
                      "design");
  const AutoSpec s = spec_fields(design);
  const bool want_tradeoff = bool_field(design, "tradeoff", true);
  AutoResult r;
  AutoTradeoff t;
  try {
    r = auto_tune(plant.G, s);
    if (want_tradeoff) t = auto_tradeoff(plant.G, s);
  } catch (const std::invalid_argument& e) {
    rethrow_as_spec_error(e);
  } catch (const std::domain_error& e) {
    rethrow_as_spec_error(e);
  }
  const bool pid = s.controller == AutoController::pid;
  json j;
  j["method"] = "auto";
  j["controller"] = pid ? "pid" : "pi";
  j["pid2"] = pid_json(r.pid);
  j["params"] = {{"Kp", r.pid.Kp},
                 {"Ti", r.pid.Ki != 0.0 ? r.pid.Kp / r.pid.Ki : 0.0},
                 {"Td", r.pid.Kp != 0.0 ? r.pid.Kd / r.pid.Kp : 0.0},
                 {"b", r.pid.b},
                 {"c", r.pid.c}};
  if (pid) {
    if (s.Tf) j["params"]["Tf"] = *s.Tf;
    else j["params"]["N"] = s.N;
  }
  j["targets"] = {{"Ms", r.Ms_target > 0.0 ? json(r.Ms_target) : json(nullptr)},
                  {"Mt", r.Mt_target > 0.0 ? json(r.Mt_target) : json(nullptr)},
                  {"pm", s.pm_deg ? json(*s.pm_deg) : json(nullptr)},
                  {"wc", s.wc ? json(*s.wc) : json(nullptr)},
                  {"noise_gain", s.noise_gain ? json(*s.noise_gain) : json(nullptr)},
                  {"focus", design.contains("focus") ? *design["focus"].value<std::string>()
                                                     : std::string("balanced")},
                  {"overshoot", s.overshoot},
                  {"Ts", s.Ts}};
  j["binding"] = r.binding;
  j["achieved"] = achieved_json(r.achieved);
  j["achieved"]["loop"] = r.verdict.loop;  // what the verdict judged (sampled or continuous)
  j["setpoint"] = {{"criterion", r.setpoint.criterion}, {"reaches_target", r.setpoint.reaches_target}};
  DesignOutcome out;
  char label[96];
  std::snprintf(label, sizeof label, "2DOF %s (auto, Ms %.2f)", pid ? "PID" : "PI", r.achieved.Ms);
  const std::string name = label;
  if (const auto& rf = r.setpoint.reference_filter) {
    json f = {{"form", rf->form},
              {"reaches_target", rf->reaches_target},
              {"realization", "002 filter type: u = Cy (F r - y), F = Cr/Cy"},
              {"overshoot", rf->overshoot},
              {"iae_setpoint", rf->iae_setpoint},
              {"max_abs_u", rf->max_abs_u}};
    if (rf->reaches_target) {
      f["pid2"] = pid_json(rf->pid);
      f["F"] = {{"num", poly_json(rf->F.num())}, {"den", poly_json(rf->F.den())}};
      if (rf->form == "rst") f["lag"] = rf->lag;
      if (rf->rst)
        f["rst"] = {{"Ts", rf->rst->Ts}, {"R", poly_json(rf->rst->R)}, {"S", poly_json(rf->rst->S)},
                    {"T", poly_json(rf->rst->T)}};
      if (rf->form == "pid2") out.alternatives.emplace_back(name + ", reference filter", rf->pid);
      else if (rf->rst) out.alternatives.emplace_back(name + ", reference filter (RST)", *rf->rst);
    }
    j["reference_filter"] = f;
  }
  if (want_tradeoff) {
    json rows = json::array();
    for (const auto& row : t.rows)
      rows.push_back({{"Ms", row.Ms},
                      {"Kp", row.pid.Kp},
                      {"Ki", row.pid.Ki},
                      {"Kd", row.pid.Kd},
                      {"b", row.pid.b},
                      {"c", row.pid.c},
                      {"iae_load", row.iae_load},
                      {"overshoot", row.overshoot},
                      {"max_abs_u", row.max_abs_u}});
    j["tradeoff"] = rows;
    j["tradeoff_unreachable"] = t.unreachable;
  }
  j["evaluations"] = r.evaluations;
  j["warnings"] = r.warnings;
  out.json = std::move(j);
  out.controller = r.pid;
  out.label = name;
  if (r.Ms_target > 0.0) out.intended_Ms = r.Ms_target;
  return out;
}

const MethodRegistrar kAuto({"auto",
                             "robustness-targeted 2DOF PID/PI for any plant: MIGO (max Ki "
                             "subject to Ms, Mt), setpoint weights on the setpoint response",
                             design_auto});

}  // namespace

}  // namespace twodof::cli
