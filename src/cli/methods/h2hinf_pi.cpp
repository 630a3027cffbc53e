// src/cli/methods/h2hinf_pi.cpp -- method "h2hinf-pi" (003_16b843c326634719.txt):
// [design] k1 (default 1), k2 (default 1), alphas (default 0, 0.1, ..., 1), resolution
// (default 0.1, the paper's grid), refine (default true: also the exact optimum off the grid),
// max_bandwidth (rad/s, > 0: the bandwidth limit's w_max; default 4 x the plant's fastest pole
// or zero, see PiRegionBox in twodof/design/h2hinf_pi.hpp).
// The load path P0 is [plant.disturbance] when given, else P (load at the plant input).
#include <cstdio>
#include <string>

#include <unistd.h>

#include "method_registry.hpp"
#include "spec_fields.hpp"
#include "twodof/design/h2hinf_pi.hpp"

namespace twodof::cli {

namespace {

nlohmann::json row_json(const TradeoffRow& r) {
  return {{"alpha", r.alpha},       {"Kup", r.gains.Kup}, {"Kwp", r.gains.Kwp},
          {"Ki", r.gains.Ki},       {"E2", r.E2},         {"Einf", r.Einf}};
}

DesignOutcome design_h2hinf_pi(const toml::table& design, const PlantSpec& plant) {
  reject_unknown_keys(design,
                      {"method", "k1", "k2", "alphas", "resolution", "refine", "max_bandwidth"},
                      "design");
  H2HinfPiOptions opt;
  opt.k1 = positive_number(design, "k1", "design", 1.0, true);
  opt.k2 = positive_number(design, "k2", "design", 1.0, true);
  if (auto a = optional_number_array(design, "alphas", "design", 1)) {
    for (double v : *a) {
      if (v < 0.0) throw SpecError("design.alphas", "every alpha must be >= 0, got " + std::to_string(v));
    }
    opt.alphas = *a;
  }
  opt.resolution = positive_number(design, "resolution", "design", 0.1);
  opt.max_bandwidth = positive_number(design, "max_bandwidth", "design", 0.0);  // 0: automatic
  if (const auto* node = design.get("refine")) {
    const auto b = node->value<bool>();
    if (!b) throw SpecError("design.refine", "must be a boolean");
    opt.refine = *b;
  }
  if (isatty(STDERR_FILENO)) {
    opt.progress = [last = -1](double f) mutable {
      const int pct = static_cast<int>(f * 100.0);
      if (pct == last) return;
      last = pct;
      std::fprintf(stderr, "\rh2hinf-pi sweep %3d %%", pct);
      if (pct >= 100) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  }
  const TransferFunction P0 = plant.Gd ? *plant.Gd : plant.G;
  H2HinfPiResult res;
  try {
    res = h2hinf_pi(plant.G, P0, opt);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    // Map the design layer's argument names onto SPEC fields.
    auto starts = [&](const char* p) { return what.rfind(p, 0) == 0; };
    if (starts("P0:")) throw SpecError("plant.disturbance", what.substr(4));
    if (starts("P:")) throw SpecError("plant", what.substr(3));
    if (starts("k1:") || starts("k2:") || starts("alphas:") || starts("resolution:") ||
        starts("max_bandwidth:")) {
      const auto colon = what.find(':');
      throw SpecError("design." + what.substr(0, colon), what.substr(colon + 2));
    }
    throw;
  }
  nlohmann::json j;
  j["method"] = "h2hinf-pi";
  const Pid2& c = res.controller;
  j["pid2"] = {{"Kp", c.Kp}, {"Ki", c.Ki}, {"Kd", c.Kd}, {"Tf", c.Tf}, {"b", c.b}, {"c", c.c}};
  j["params"] = {{"Kup", res.chosen.Kup}, {"Kwp", res.chosen.Kwp}, {"Ki", res.chosen.Ki}};
  nlohmann::json rows = nlohmann::json::array(), exact = nlohmann::json::array();
  for (const auto& r : res.grid) rows.push_back(row_json(r));
  for (const auto& r : res.exact) exact.push_back(row_json(r));
  j["tradeoff"] = rows;
  j["tradeoff_exact"] = exact;
  j["knee"] = {{"index", res.knee}, {"alpha", res.grid[res.knee].alpha}};
  j["E2_min"] = {{"grid", res.E2_min_grid}, {"exact", res.E2_min_exact}};
  j["region"] = {{"Kwp_min", res.region.Kwp_min},
                 {"Kwp_max", res.region.Kwp_max},
                 {"Ki_max", res.region.Ki_max},
                 {"w_max", res.region.w_max},
                 {"Kmax", res.region.Kmax},
                 {"limited", res.region.limited}};
  j["weights"] = {{"k1", opt.k1}, {"k2", opt.k2}, {"resolution", opt.resolution}};
  j["warnings"] = res.warnings;
  DesignOutcome out;
  out.json = std::move(j);
  out.controller = res.controller;
  char label[128];
  std::snprintf(label, sizeof label, "2DOF PI (h2hinf-pi, alpha = %g, k1 = %g, k2 = %g)",
                res.grid[res.knee].alpha, opt.k1, opt.k2);
  out.label = label;
  return out;
}

const MethodRegistrar kH2HinfPi({"h2hinf-pi",
                                 "2DOF PI by mixed H2/H-inf trade-off, the knee of min Einf "
                                 "s.t. E2 <= min E2 + alpha (003_16b843c326634719.txt)",
                                 design_h2hinf_pi});

}  // namespace

}  // namespace twodof::cli
