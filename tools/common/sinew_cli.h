// The command line of Sinew's programs (lift-study, lift-analyze, lift-simulate,
// mtg-curves, rbdl-urdf-inspect): CLI11 with the same --help, --version, error
// format and number checks everywhere. Header-only, for the tools alone: the
// libraries never depend on it.
#ifndef SINEW_TOOLS_CLI_H
#define SINEW_TOOLS_CLI_H

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#ifndef SINEW_VERSION
#error "SINEW_VERSION (the project version) must be defined by the build"
#endif

namespace sinew {
namespace cli {

/// A decimal integer in [lo, hi]: rejects fractions ("3.7"), exponents ("1e3"),
/// hexadecimal, trailing characters and values that overflow, so that a count
/// can never become a silently truncated or undefined value.
inline CLI::Validator integerIn(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const std::string expected = "expected an integer in " + range + ", got '" + text + "'";
        size_t k = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
        if (k == text.size()) return expected;
        for (size_t i = k; i < text.size(); ++i)
          if (text[i] < '0' || text[i] > '9') return expected;
        errno = 0;
        const long long value = std::strtoll(text.c_str(), nullptr, 10);
        if (errno == ERANGE || value < lo || value > hi) return expected;
        return "";
      },
      "INT in " + range, "integer in " + range);
}

/// A finite number (strtod syntax) with `accept(value)` true; `what` describes
/// the accepted values in the message, e.g. "a positive number".
template <typename Accept>
CLI::Validator numberWhere(const std::string& what, Accept accept) {
  return CLI::Validator(
      [what, accept](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(begin, &end);
        if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(value) ||
            !accept(value))
          return "expected " + what + ", got '" + text + "'";
        return "";
      },
      what, what);
}

/// A finite number > 0.
inline CLI::Validator positiveNumber() {
  return numberWhere("a positive number", [](double v) { return v > 0.; });
}
/// A finite number >= 0.
inline CLI::Validator nonNegativeNumber() {
  return numberWhere("a finite number >= 0", [](double v) { return v >= 0.; });
}
/// A finite number in [lo, hi].
inline CLI::Validator numberIn(double lo, double hi) {
  std::ostringstream what;
  what << "a number in [" << lo << ", " << hi << "]";
  return numberWhere(what.str(), [lo, hi](double v) { return v >= lo && v <= hi; });
}

/// One of `choices` (exact spelling).
inline CLI::Validator oneOf(const std::vector<std::string>& choices) {
  std::string list;
  for (size_t k = 0; k < choices.size(); ++k)
    list += (k == 0 ? "'" : k + 1 == choices.size() ? " or '" : ", '") + choices[k] + "'";
  return CLI::Validator(
      [choices, list](std::string& text) -> std::string {
        for (const std::string& c : choices)
          if (text == c) return "";
        return "expected " + list + ", got '" + text + "'";
      },
      list, "one of " + list);
}

/// The options every program has besides --help: --version (the project version).
inline void addCommonOptions(CLI::App& app) {
  app.set_version_flag("--version", app.get_name() + " (Sinew) " SINEW_VERSION);
}

/// Parses the command line. Returns -1 when the program goes on; otherwise the
/// exit status it must return: 0 after --help or --version (printed on stdout),
/// 2 after a usage error, printed on stderr as "<program>: error: <what>" (the
/// message names the option and the value).
inline int parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n"
              << "Run '" << app.get_name() << " --help' for the options.\n";
    return 2;
  }
}

}  // namespace cli
}  // namespace sinew

#endif
