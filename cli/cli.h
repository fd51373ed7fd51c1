#pragma once
// The command lines of every program, on CLI11 (Debian's libcli11-dev, header-only). What all programs share:
// - parseArguments: `--help` (or `-h`) anywhere before `--` prints the help of the (sub)command it follows,
//   and wins over every other problem (CLI11 alone would check the values first, so `--threads x --help`
//   would fail). The first problem CLI11 finds is thrown as a one-line ConfigError, never as CLI11's
//   multi-line usage dump.
// - applyJsonSettings: a JSON object of settings (keys: long option names, '_' for '-') applied to the
//   options the command line left unset, so the command line overrides the file; every problem is collected.
// - runProgram: the one way a main turns exceptions into `<program>: error: <what>` lines and exit codes.
// - validators declared with the options. The numeric ones accept plain decimal text only and hand CLI11
//   the canonical form, because CLI11 converts integers with base 0 ("010" would be 8, "0x10" 16) and lets
//   "-5" through for unsigned types; floating ones must be finite.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>

namespace xpmarl {

// Sets what every program's app does alike: defaults shown in --help, no CLI11 usage dump on errors.
void configureApp(CLI::App& app);

// Parses args (without the program name). Returns false if --help was asked for (the help text is then on
// help_out and nothing else was checked), true if the options were parsed. Throws ConfigError (one line).
bool parseArguments(CLI::App& app, const std::vector<std::string>& args, std::ostream& help_out);
bool parseArguments(CLI::App& app, int argc, char** argv, std::ostream& help_out);

// Applies `settings` (a JSON object) to the options of `app` not given on the command line. Flags take JSON
// booleans; other options strings, numbers or booleans (as true/false), list options also arrays of strings
// (an empty array leaves the default). Options marked configurable(false) are unknown here. Each problem (unknown key,
// wrong type, a value an option's validator refuses) is appended as "WHERE: <problem>".
void applyJsonSettings(CLI::App& app, const nlohmann::json& settings, const std::string& where,
                       std::vector<std::string>& problems);

// Runs a program's body and returns its exit code. ConfigError: one line per problem, exit 2; any other
// xpmarl::Error: one line, exit 2; any other exception: one line, exit `unexpected_exit`.
int runProgram(const std::string& program, const std::function<int()>& body, int unexpected_exit = 2);

// An integer in [min, max] (decimal text).
CLI::Validator integerIn(std::int64_t min, std::int64_t max);
// An integer >= min that fits an int.
CLI::Validator integerAtLeast(std::int64_t min);
// An integer in [0, 2^64).
CLI::Validator unsignedInteger();
// A finite number > min.
CLI::Validator numberAbove(double min);
// An existing, readable, non-empty regular file (io/paths.h inputFileProblem).
CLI::Validator inputFile();
// A file that can be written: its directory exists and is writable (io/paths.h outputFileProblem).
CLI::Validator outputFile();
// An existing directory.
CLI::Validator existingDirectory();
// HOST:PORT, PORT in 0..65535.
CLI::Validator hostPort();
// on|off (also true|false, 1|0), handed on as true|false.
CLI::Validator onOff();

}  // namespace xpmarl
