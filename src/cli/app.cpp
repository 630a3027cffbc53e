// src/cli/app.cpp -- the `twodof` command line (CLI11).  Subcommands are thin: each parses
// its arguments into a struct of commands.hpp and calls the command's function.  All error
// reporting is here: one line "twodof: error: <where>: <what>" on stderr, exit status 2.
#include "app.hpp"

#include <CLI/CLI.hpp>
#include <toml++/toml.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "error_message.hpp"
#include "method_registry.hpp"
#include "plant_spec.hpp"

namespace twodof::cli {
namespace {

// --out's rule and the --overwrite flag, the same for every command that writes files
// (report/output_folder.hpp).
constexpr const char* kOutFolderRule =
    "Into an existing folder only these files are written, each atomically; nothing else there\n"
    "changes. A same-named file is replaced only if twodof wrote it (.twodof-manifest.json)\n"
    "and it is unchanged since; otherwise exit 2 and nothing is written, unless --overwrite.\n";

void add_overwrite_flag(CLI::App* cmd, bool& overwrite) {
  cmd->add_flag("--overwrite", overwrite,
                "replace same-named files in --out that twodof did not write (never a folder)");
}

int error_line(const std::string& msg, int status = 2) {
  std::cerr << "twodof: error: " << msg << "\n";
  return status;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"twodof -- two-degree-of-freedom control: design, analyze, simulate, deploy"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("twodof 0.1.0"));
  app.footer(
      "Examples:\n"
      "  twodof demo\n"
      "  twodof design examples/001_rst_worked_example.toml --json\n"
      "  twodof analyze examples/000_linear_motor_wc12.toml\n"
      "  twodof simulate examples/000_linear_motor_wc12.toml --out out/\n"
      "  twodof codegen examples/000_linear_motor_wc12.toml --lang c --type q31 --out gen/\n"
      "  twodof identify step.csv --model fopdt --spec plant.toml\n"
      "  twodof tune examples/000_linear_motor_wc12.toml\n"
      "SPEC files are TOML: [plant], [design], [simulation] (see examples/ and docs/spec.md).");

  int status = 0;
  DemoArgs demo;
  auto* demo_cmd = app.add_subcommand(
      "demo", "The main job: linear-motor 2DOF PID (000_19de9c8b5b6f5d84.txt), report in ./twodof-demo/");
  demo_cmd->add_option("--out", demo.out, "report folder")->capture_default_str();
  add_overwrite_flag(demo_cmd, demo.overwrite);
  demo_cmd->footer(std::string("Example:\n  twodof demo            # writes ./twodof-demo/report.html\n") +
                   kOutFolderRule);
  demo_cmd->callback([&] { status = demo_command(demo); });

  DesignArgs design;
  auto* design_cmd = app.add_subcommand("design", "Design the controller a SPEC asks for");
  design_cmd->add_option("spec", design.spec, "SPEC file (TOML)")->required();
  design_cmd->add_flag("--json", design.json, "print one JSON object (ARCHITECTURE.md keys)");
  {
    std::string methods = "Example:\n  twodof design examples/001_rst_worked_example.toml --json\n"
                          "Methods ([design] method = ...):\n";
    for (const auto& name : method_names())
      methods += "  " + name + ": " + find_method(name)->summary + "\n";
    design_cmd->footer(methods);
  }
  design_cmd->callback([&] { status = design_command(design); });

  AnalyzeArgs analyze;
  auto* analyze_cmd = app.add_subcommand(
      "analyze", "Margins, norms, poles and gang-of-six peaks of a designed loop");
  analyze_cmd->add_option("spec", analyze.spec, "SPEC file (TOML)")->required();
  analyze_cmd->add_flag("--json", analyze.json, "print one JSON object");
  analyze_cmd->footer("Example:\n  twodof analyze examples/000_linear_motor_wc12.toml --json");
  analyze_cmd->callback([&] { status = analyze_command(analyze); });

  SimulateArgs simulate;
  auto* simulate_cmd = app.add_subcommand(
      "simulate", "Simulate the sampled-data loop; write result.json, timeseries.csv, report.html");
  simulate_cmd->add_option("spec", simulate.spec, "SPEC file (TOML)")->required();
  simulate_cmd->add_option("--out", simulate.out, "output folder")->required();
  add_overwrite_flag(simulate_cmd, simulate.overwrite);
  simulate_cmd->footer(
      std::string("Example:\n  twodof simulate examples/000_linear_motor_wc12.toml --out out/motor\n") +
      kOutFolderRule);
  simulate_cmd->callback([&] { status = simulate_command(simulate); });

  CodegenArgs codegen;
  auto* codegen_cmd = app.add_subcommand(
      "codegen", "Emit C99 for a designed or given controller (double, float, Q31)");
  codegen_cmd->add_option("spec", codegen.spec, "SPEC file (TOML)")->required();
  codegen_cmd->add_option("--lang", codegen.lang, "output language")
      ->check(CLI::IsMember({"c"}))
      ->capture_default_str();
  codegen_cmd->add_option("--type", codegen.type, "arithmetic")
      ->check(CLI::IsMember({"double", "float", "q31"}))
      ->capture_default_str();
  codegen_cmd->add_option("--out", codegen.out, "output folder")->required();
  add_overwrite_flag(codegen_cmd, codegen.overwrite);
  codegen_cmd->add_flag("--allow-unstable", codegen.allow_unstable,
                        "emit code even when the designed loop is unstable (refused otherwise)");
  codegen_cmd->footer(
      std::string(
          "Examples:\n  twodof codegen spec.toml --lang c --type q31 --out gen/\n"
          "    where spec.toml holds [controller] form = \"pid2\", Kp, Ki, Kd, Tf, b, c, Ts, ...\n"
          "    (or form = \"rst\" with R, S, T; form = \"switching-pi\" with delta, mu, delta1, ...)\n"
          "  twodof codegen examples/004_pmsm_speed.toml --lang c --type float --out gen/\n"
          "    the designed controller of a SPEC (here the switching 2DOF PI of paper 004)\n"
          "Q31: the full scales [codegen] (or [controller], on a [plant]) does not give are computed\n"
          "from the loop of [simulation] run in double; the header states them and what set them.\n"
          "An unchanged file is left untouched (its time stamp too), so a build does not redo it.\n") +
      kOutFolderRule);
  codegen_cmd->callback([&] { status = codegen_command(codegen); });

  IdentifyArgs identify;
  auto* identify_cmd = app.add_subcommand(
      "identify", "Fit fopdt, sopdt, ipdt or ifopdt to step/bump/PRBS data, or analyse a relay test");
  identify_cmd->add_option("data", identify.data, "experiment data (CSV with a header)")->required();
  identify_cmd->add_option("--time", identify.time, "time column [s]")->capture_default_str();
  identify_cmd->add_option("--input", identify.input, "input column")->capture_default_str();
  identify_cmd->add_option("--output", identify.output, "output column")->capture_default_str();
  identify_cmd->add_option("--model", identify.model, "model structure")
      ->check(CLI::IsMember({"fopdt", "sopdt", "ipdt", "ifopdt", "auto"}))
      ->capture_default_str();
  identify_cmd->add_option("--initial-input", identify.initial_input,
                           "input before the first sample (the record starts at the step)");
  identify_cmd->add_option("--max-delay", identify.max_delay,
                           "largest delay searched [s] (0: half the record)")
      ->check(CLI::NonNegativeNumber);
  identify_cmd->add_flag("--json", identify.json,
                         "print one JSON object: model, params, stddev, fit, aic, samples");
  identify_cmd->add_option("--spec", identify.spec_out, "write the [plant] table to this file");
  identify_cmd->add_option("--out", identify.out,
                           "write identify.html (relay.html with --relay) into this folder");
  add_overwrite_flag(identify_cmd, identify.overwrite);
  identify_cmd->add_option("--input-unit", identify.input_unit, "unit of the input (report axes)");
  identify_cmd->add_option("--output-unit", identify.output_unit, "unit of the output (report axes)");
  identify_cmd->add_flag("--relay", identify.relay,
                         "a relay-feedback experiment: Ku, Pu, FOPDT, AMIGO and ZN rules");
  identify_cmd->add_option("--hysteresis", identify.hysteresis,
                           "relay hysteresis eps (default: estimated from the data)");
  identify_cmd->add_option("--gain", identify.gain,
                           "static gain for the relay FOPDT when the data hold no step");
  identify_cmd->footer(
      "Examples:\n"
      "  twodof identify step.csv --model fopdt --spec plant.toml\n"
      "  twodof identify examples/data/tclab_step_test.csv --time Time --input Q1 --output T1 \\\n"
      "      --initial-input 0 --model auto --out report/ --output-unit degC --input-unit %\n"
      "  twodof identify relay.csv --relay --json\n"
      "In a SPEC: [plant] identify = { file = \"step.csv\", model = \"fopdt\" } (path relative "
      "to the SPEC).\n" + std::string(kOutFolderRule) +
      "--spec writes its file by the same rule.");
  identify_cmd->callback([&] { status = identify_command(identify); });

  TuneArgs tune;
  auto* tune_cmd = app.add_subcommand(
      "tune", "Tune a SPEC's design in the browser: a knob per parameter, live plots, the verdict");
  tune_cmd->add_option("spec", tune.spec, "SPEC file (TOML); the only file the server reads")->required();
  tune_cmd->add_option("--port", tune.port, "TCP port (0: a free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  tune_cmd->add_flag("--no-open", tune.no_open, "do not open the browser (xdg-open)");
  tune_cmd->add_option("--exit-after", tune.exit_after, "stop after S seconds (default: at Ctrl-C)")
      ->check(CLI::PositiveNumber);
  tune_cmd->add_option("--host", tune.host,
                       "listen on this address instead of 127.0.0.1 (reachable from the network, "
                       "without authentication)");
  tune_cmd->footer(
      "Example:\n  twodof tune examples/000_linear_motor_wc12.toml\n"
      "The URL is the first line on stdout. The page drives the same design, verdict and\n"
      "simulation as the command line; \"Save SPEC\" downloads a TOML that `twodof design`\n"
      "reproduces, \"Export C\" the code `twodof codegen` writes (docs/tune.md).");
  tune_cmd->callback([&] { status = tune_command(tune); });

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return error_line(std::string("command line: ") + e.what());
  } catch (...) {
    const ErrorMessage e = error_message(std::current_exception());
    return error_line(e.text, e.status);
  }
  return status;
}

}  // namespace twodof::cli
