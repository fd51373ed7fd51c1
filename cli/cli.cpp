#include "cli.h"

#include <sys/stat.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/paths.h"

namespace xpmarl {
namespace {

// Plain decimal integer text (an optional sign, then digits) into a 64-bit value; false otherwise.
template <typename T>
bool parseDecimal(const std::string& text, T& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return false;
  const auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}

std::string got(const std::string& text) { return ", got '" + text + "'"; }

std::string formatNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// The text CLI11 would read for a JSON value, or false for a type no option takes.
bool jsonScalarText(const nlohmann::json& v, std::string& out) {
  if (v.is_string()) return out = v.get<std::string>(), true;
  if (v.is_number_unsigned()) return out = std::to_string(v.get<std::uint64_t>()), true;
  if (v.is_number_integer()) return out = std::to_string(v.get<std::int64_t>()), true;
  if (v.is_number_float()) return out = v.dump(), true;
  if (v.is_boolean()) return out = v.get<bool>() ? "true" : "false", true;
  return false;
}

}  // namespace

void configureApp(CLI::App& app) {
  app.option_defaults()->always_capture_default();
  app.get_formatter()->column_width(32);
}

bool parseArguments(CLI::App& app, const std::vector<std::string>& args, std::ostream& help_out) {
  // --help first: CLI11 would validate every value before looking at it.
  CLI::App* current = &app;
  std::string above;  // the names of the commands above `current`, for its usage line
  for (const std::string& a : args) {
    if (a == "--") break;
    if (a == "--help" || a == "-h") {
      help_out << current->help(above);
      return false;
    }
    for (CLI::App* sub : current->get_subcommands([](CLI::App*) { return true; })) {
      if (!sub->check_name(a)) continue;
      above = above.empty() ? current->get_name() : above + " " + current->get_name();
      current = sub;
      break;
    }
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::ExtrasError& e) {
    throw ConfigError({oneLine(e.what()) + " (see --help)"});
  } catch (const CLI::ParseError& e) {
    throw ConfigError({oneLine(e.what())});
  }
  return true;
}

bool parseArguments(CLI::App& app, int argc, char** argv, std::ostream& help_out) {
  return parseArguments(app, std::vector<std::string>(argv + 1, argv + argc), help_out);
}

void applyJsonSettings(CLI::App& app, const nlohmann::json& settings, const std::string& where,
                       std::vector<std::string>& problems) {
  for (const auto& [key, value] : settings.items()) {
    std::string name = key;
    for (char& c : name)
      if (c == '_') c = '-';
    CLI::Option* opt = app.get_option_no_throw("--" + name);
    if (!opt || !opt->get_configurable()) {
      problems.push_back(where + ": unknown setting '" + key + "'");
      continue;
    }
    if (opt->count() > 0) continue;  // the command line wins
    std::vector<std::string> texts;
    bool ok = true;
    if (opt->get_expected_min() == 0) {  // a flag (as CLI11 itself tells them apart)
      ok = value.is_boolean();
      if (ok) texts.push_back(value.get<bool>() ? "true" : "false");
    } else if (value.is_array()) {
      for (const auto& item : value) {  // lists are of names (files): strings only
        ok = ok && item.is_string();
        if (ok) texts.push_back(item.get<std::string>());
      }
      if (ok && texts.empty()) continue;  // an empty list is the default
    } else {
      std::string t;
      ok = jsonScalarText(value, t);
      texts.push_back(t);
    }
    if (!ok) {
      problems.push_back(where + ": setting '" + key + "' has the wrong type");
      continue;
    }
    try {
      opt->add_result(texts);
      opt->run_callback();
    } catch (const CLI::ParseError& e) {
      problems.push_back(where + ": " + oneLine(e.what()));
    }
  }
}

int runProgram(const std::string& program, const std::function<int()>& body, int unexpected_exit) {
  try {
    return body();
  } catch (const ConfigError& e) {
    for (const std::string& p : e.problems) std::cerr << program << ": error: " << oneLine(p) << "\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << program << ": error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << oneLine(e.what()) << "\n";
    return unexpected_exit;
  }
}

CLI::Validator integerIn(std::int64_t min, std::int64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) {
        std::int64_t v = 0;
        if (!parseDecimal(text, v) || v < min || v > max)
          return "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]" + got(text);
        text = std::to_string(v);
        return std::string();
      },
      "");
}

CLI::Validator integerAtLeast(std::int64_t min) {
  return CLI::Validator(
      [min](std::string& text) {
        std::int64_t v = 0;
        if (!parseDecimal(text, v) || v < min || v > std::numeric_limits<int>::max())
          return "expected an integer >= " + std::to_string(min) + got(text);
        text = std::to_string(v);
        return std::string();
      },
      "");
}

CLI::Validator unsignedInteger() {
  return CLI::Validator(
      [](std::string& text) {
        std::uint64_t v = 0;
        if (text.empty() || text[0] == '-' || !parseDecimal(text, v))
          return "expected an integer in [0, 2^64)" + got(text);
        text = std::to_string(v);
        return std::string();
      },
      "");
}

CLI::Validator numberAbove(double min) {
  return CLI::Validator(
      [min](std::string& text) {
        char* end = nullptr;
        const double v = text.empty() || std::isspace(static_cast<unsigned char>(text[0]))
                             ? std::nan("")
                             : std::strtod(text.c_str(), &end);
        if (!end || *end != '\0' || !std::isfinite(v) || !(v > min))
          return "expected a number > " + formatNumber(min) + got(text);
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        text = buf;
        return std::string();
      },
      "");
}

CLI::Validator inputFile() {
  return CLI::Validator(
      [](std::string& path) {
        const std::string p = inputFileProblem(path);
        return p.empty() ? p : "'" + path + "': " + p;
      },
      "");
}

CLI::Validator outputFile() {
  return CLI::Validator(
      [](std::string& path) {
        const std::string p = outputFileProblem(path);
        return p.empty() ? p : "'" + path + "': " + p;
      },
      "");
}

CLI::Validator existingDirectory() {
  return CLI::Validator(
      [](std::string& path) {
        struct stat st {};
        if (::stat(path.c_str(), &st) != 0) return "'" + path + "': " + std::strerror(errno);
        if (!S_ISDIR(st.st_mode)) return "'" + path + "': not a directory";
        return std::string();
      },
      "");
}

CLI::Validator hostPort() {
  return CLI::Validator(
      [](std::string& text) {
        const auto colon = text.rfind(':');
        std::int64_t port = -1;
        if (colon == std::string::npos || colon == 0 || !parseDecimal(text.substr(colon + 1), port) || port < 0 ||
            port > 65535)
          return "expected HOST:PORT (PORT 0..65535)" + got(text);
        return std::string();
      },
      "");
}

CLI::Validator onOff() {
  return CLI::Validator(
      [](std::string& text) {
        if (text == "on" || text == "true" || text == "1") return text = "true", std::string();
        if (text == "off" || text == "false" || text == "0") return text = "false", std::string();
        return "expected on or off" + got(text);
      },
      "");
}

}  // namespace xpmarl
