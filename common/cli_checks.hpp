#pragma once
// Command-line checks shared by the programs (CLI11 validators) whose stock messages say too
// little: CLI::NonNegativeNumber prints its range as 0 to 1.8e308.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "common/input_error.hpp"

namespace pe {

// A seed: a whole number >= 0. A negative one is refused rather than wrapped to 2^64 - n.
inline CLI::Validator SeedCheck() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
          return "a seed must be a whole number >= 0, got '" + text + "'";
        }
        return "";
      },
      "SEED>=0");
}

// Parses the command line. When that ends the program (--help: exit 0; a bad or missing flag:
// CLI11's message, exit 2), returns the exit code; otherwise nothing, and the program goes on.
inline std::optional<int> ParseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace pe
