// The exit codes every executable uses (docs/command-line.md, "Exit codes").
#pragma once

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

namespace rm::exit_code {

constexpr int kOk = 0;
// Something that is not the input's fault: an output could not be written, a child process
// could not be started.
constexpr int kFailure = 1;
// Bad input: command line, config key or value, data file, output folder. Printed as one
// message before anything is written.
constexpr int kBadInput = 2;
// The run went unstable (non-finite state, a body escaped); what it had is written.
constexpr int kUnstable = 3;
// The run finished but its result is incomplete: ribbons that never hit (clumped_mill), no
// trial within tolerance (calibrate), runs that did not finish (campaign).
constexpr int kIncomplete = 4;
// Interrupted by SIGINT or SIGTERM; whole results so far are written and marked so.
constexpr int kInterrupted = 130;

// Parses the command line. Returns -1 to go on, or the code to exit with: 0 after --help,
// kBadInput (with CLI11's message) for any syntax error, instead of CLI11's own codes.
inline int parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n"
              << "Run with --help for the options.\n";
    return kBadInput;
  }
  return -1;
}

}  // namespace rm::exit_code
