#pragma once
// src/cli/commands.hpp -- one function per subcommand; app.cpp parses the command line
// (CLI11) and calls these.  Each returns the exit status; bad input throws SpecError or
// std::invalid_argument, which app.cpp prints as one line "twodof: error: <where>: <what>"
// and turns into exit status 2.  Nothing partial is written on error: a command that writes
// files computes them all first, then hands them to report::write_output_files (each file
// atomically, never over a file twodof did not write unless `overwrite`).
#include <optional>
#include <string>
#include <vector>

#include "design_runner.hpp"
#include "twodof/report/output_folder.hpp"

namespace twodof::cli {

struct DesignArgs { std::string spec; bool json = false; };
struct AnalyzeArgs { std::string spec; bool json = false; };
struct SimulateArgs { std::string spec; std::string out; bool overwrite = false; };
struct CodegenArgs {
  std::string spec;
  std::string lang = "c";         ///< only "c"
  std::string type = "double";    ///< "double" | "float" | "q31"
  std::string out;
  bool overwrite = false;         ///< --overwrite: replace same-named files twodof did not write
  bool allow_unstable = false;    ///< emit code for a design whose verdict is unstable
};
struct DemoArgs { std::string out = "twodof-demo"; bool overwrite = false; };
struct IdentifyArgs {
  std::string data;                    ///< the experiment (CSV)
  std::string time = "t", input = "u", output = "y";  ///< column names
  std::string model = "auto";          ///< fopdt | sopdt | ipdt | ifopdt | auto
  std::optional<double> initial_input; ///< input before the record (it starts at the step)
  double max_delay = 0.0;              ///< 0: half the record after the first input change
  bool json = false;
  std::string spec_out;                ///< --spec OUT.toml: the [plant] table
  std::string out;                     ///< --out DIR: DIR/identify.html
  std::string input_unit, output_unit; ///< axis units of the report
  bool relay = false;                  ///< a relay-feedback experiment
  std::optional<double> hysteresis, gain;
  bool overwrite = false;              ///< replace files twodof did not write (--spec, --out)
};
struct TuneArgs {
  std::string spec;
  int port = 8765;                  ///< 0: a free port
  bool no_open = false;             ///< do not start the browser
  std::optional<double> exit_after; ///< stop after this many seconds (tests)
  std::string host = "127.0.0.1";   ///< listening address (another only when asked for)
};

// The commands' results in memory, exactly as the commands print or write them: the
// commands add only the reading of the SPEC file and the output (stdout, --out).  Tests and the
// fuzz harness (fuzz/fuzz_spec.cpp) call these; none reads or writes a file (beyond a
// [plant] identify data file the SPEC names).
std::string design_output(const DesignedSpec& d, bool json);    // design_command.cpp
std::string analyze_output(const DesignedSpec& d, bool json);   // analyze_command.cpp
/// result.json, timeseries.csv, report.html; `title` names the SPEC in the report.
std::vector<report::OutputFile> simulate_files(const DesignedSpec& d, const std::string& title);
/// <name>.h and <name>.c of the [controller] or [design] of a parsed SPEC; the generator's
/// warnings (printed by the command on stderr) go to `warnings` when given.
std::vector<report::OutputFile> codegen_files(const toml::table& spec, const std::string& type,
                                              bool allow_unstable,
                                              std::vector<std::string>* warnings = nullptr,
                                              std::string* realization = nullptr);
/// runtime::derive's refusal "field: problem" of a designed controller's code, named where the
/// user sets the field: the Q31 full scales are [codegen]'s keys, the limits [simulation]'s
/// (every designed controller takes u_min, u_max from there), and a full scale the problem
/// mentions is named as [codegen]'s too; anything else stays "design".
SpecError codegen_design_error(const std::string& what);

int design_command(const DesignArgs& a);
int analyze_command(const AnalyzeArgs& a);
int simulate_command(const SimulateArgs& a);
int codegen_command(const CodegenArgs& a);   // src/cli/codegen_command.cpp
int demo_command(const DemoArgs& a);
int identify_command(const IdentifyArgs& a);  // src/cli/identify_command.cpp
int tune_command(const TuneArgs& a);          // src/cli/tune_command.cpp

}  // namespace twodof::cli
