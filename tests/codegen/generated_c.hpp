#pragma once
// tests/codegen/generated_c.hpp -- compile generated C with a driver and run it on an input
// file (tests/codegen): the files go to a fresh folder, removed afterwards.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/run_command.hpp"
#include "twodof/codegen/c_codegen.hpp"
#include "twodof/runtime/smith.hpp"

namespace twodof::testing {

inline const char* c_type_name(codegen::CType t) {
  return t == codegen::CType::f64 ? "double" : (t == codegen::CType::f32 ? "float" : "int32_t");
}

/// NAME.h, NAME.c and driver.c (text `driver`) compiled by `compiler` with `flags` (plus extra
/// sources, e.g. a second controller's files), run as `drv in.txt out.txt` on `input`; the
/// output file's lines.  A failed build or run is a test failure (and no lines).
inline std::vector<std::string> compile_and_run_c(const std::vector<std::pair<std::string, codegen::CFiles>>& units,
                                                  const std::string& driver, const std::string& input,
                                                  const std::string& flags,
                                                  const std::string& compiler = TWODOF_C_COMPILER) {
  namespace fs = std::filesystem;
  const fs::path dir = fresh_temp_dir("twodof-codegen");
  std::string sources = (dir / "driver.c").string();
  for (const auto& [name, f] : units) {
    std::ofstream(dir / (name + ".h")) << f.header;
    std::ofstream(dir / (name + ".c")) << f.source;
    sources += " " + (dir / (name + ".c")).string();
  }
  std::ofstream(dir / "driver.c") << driver;
  std::ofstream(dir / "in.txt") << input;
  std::vector<std::string> lines;
  const auto built = run_command(compiler + " " + flags + " -I" + dir.string() + " " + sources + " -lm -o " +
                                 (dir / "drv").string());
  EXPECT_EQ(built.status, 0) << built.err << "\n" << (units.empty() ? "" : units.front().second.source);
  if (built.status == 0) {
    const auto ran = run_command((dir / "drv").string() + " " + (dir / "in.txt").string() + " " + (dir / "out.txt").string());
    EXPECT_EQ(ran.status, 0) << ran.err;
    std::ifstream fo(dir / "out.txt");
    for (std::string line; std::getline(fo, line);) lines.push_back(line);
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return lines;
}

/// The generated C's output lines against the runtime's, sample for sample (the first three
/// differences reported).
inline void expect_same_lines(const std::vector<std::string>& c, const std::vector<std::string>& rt) {
  ASSERT_EQ(c.size(), rt.size());
  int differ = 0;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k] != rt[k] && differ++ < 3) ADD_FAILURE() << "sample " << k << ": C " << c[k] << ", runtime " << rt[k];
  EXPECT_EQ(differ, 0);
}

/// The runtime's parameters of a SmithRuntimeParams (the same taps, in the same order).
template <int MaxTaps>
runtime::SmithParams<MaxTaps> smith_params(const codegen::SmithRuntimeParams& s) {
  runtime::SmithParams<MaxTaps> p;
  for (const auto& t : s.F) p.F[p.nF++] = t;
  for (const auto& t : s.H) p.H[p.nH++] = t;
  for (const auto& t : s.G) p.G[p.nG++] = t;
  for (const auto& t : s.GT) p.GT[p.nGT++] = t;
  p.Ts = s.Ts; p.u_min = s.u_min; p.u_max = s.u_max; p.y_full_scale = s.y_full_scale; p.u_full_scale = s.u_full_scale;
  p.anti_windup = s.anti_windup;
  return p;
}

}  // namespace twodof::testing
