// wheelleg: design-optimisation toolkit for wheel-leg transformable robots.
// Exit status: 0 success, 2 invalid input (stderr names the flag or file/JSON path, stdout
// stays empty), 1 internal failure.
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/version.hpp"

namespace wheelleg::cli {
// Design optimisation (cmd_optimize.cpp, cmd_merge.cpp).
void setup_optimize(CLI::App& app);
void setup_merge(CLI::App& app);
}  // namespace wheelleg::cli

int main(int argc, char** argv) {
  using namespace wheelleg;
  // Temporary output files and staged output folders are removed on SIGINT/SIGTERM/SIGHUP.
  io::install_output_cleanup_handlers();
  // Every argument must be UTF-8: values reach JSON output (file names, the command line).
  for (int i = 1; i < argc; ++i) {
    if (io::valid_utf8(argv[i])) continue;
    const std::string arg = argv[i];
    std::string flag = arg.rfind("--", 0) == 0 ? arg.substr(0, arg.find('=')) : "";
    if (flag.empty() && i > 1 && argv[i - 1][0] == '-') flag = argv[i - 1];
    std::cerr << "wheelleg: " << (io::valid_utf8(flag) && !flag.empty() ? flag : "argument " + std::to_string(i))
              << ": not valid UTF-8\n";
    return kExitInput;
  }
  cli::set_command_line(argc, argv);
  CLI::App app{"wheelleg: design optimisation for wheel-leg transformable robots (SWhegPro, SWhegPro3)"};
  app.set_version_flag("--version", std::string("wheelleg ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough(false);
  // A global switch, accepted anywhere on the line and removed before parsing.
  app.add_flag("--full-precision",
               "Print every digit in text output (default: 0.001 mm, 0.01 deg; --json always keeps full precision)");
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::string(argv[i]) == "--full-precision") {
      cli::set_full_precision(true);
      continue;
    }
    args.push_back(argv[i]);
  }
  const int nargs = static_cast<int>(args.size());

  cli::setup_stair(app);
  cli::setup_specific_resistance(app);
  cli::setup_max_load(app);
  cli::setup_drive(app);
  cli::setup_run(app);
  cli::setup_reproduce(app);
  cli::setup_smoothness(app);
  cli::setup_gait(app);
  cli::setup_wheelbase(app);
  cli::setup_climb(app);
  cli::setup_rod_length(app);
  cli::setup_rod_table(app);
  cli::setup_plan(app);
  cli::setup_rim_angle(app);
  cli::setup_rim(app);
  cli::setup_export(app);
  cli::setup_simulate(app);
  cli::setup_optimize(app);
  cli::setup_merge(app);
  cli::setup_problems(app);
  cli::annotate_help(app);

  try {
    // Fault injection for the end-to-end test of the internal-failure path (exit 1).
    if (const char* fault = std::getenv("WHEELLEG_FAULT_INJECT"); fault && std::string(fault) == "internal")
      app.parse_complete_callback([] { throw std::logic_error("injected internal fault"); });
    cli::check_command_line(app, nargs, args.data());
    app.parse(nargs, args.data());
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "wheelleg: " << cli::explain_parse_error(app, e) << "\n";
    return kExitInput;
  } catch (const InputError& e) {
    std::cerr << "wheelleg: " << e.what() << "\n";
    return kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "wheelleg: internal error: " << e.what() << "\n";
    return kExitInternal;
  } catch (...) {
    std::cerr << "wheelleg: internal error: unknown exception\n";
    return kExitInternal;
  }
  // A result that could not be written (a full disk, a closed pipe) is not a success.
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "wheelleg: internal error: writing to stdout failed\n";
    return kExitInternal;
  }
  return kExitOk;
}
