// The examples' command line: one small parser (arguments in order, --help, an error message
// followed by the usage and exit status 2) and the folder the examples write into.
#pragma once

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace iksph::examples {

/// Reads the whole of `text` as a number of type T (an integer type: decimal digits; a floating
/// type: std::from_chars' general format, e.g. "4000" or "1e6"). False on anything else: "",
/// "12x", "1e3" for an integer; `out` is then unspecified.
template <class T>
bool parse_number(std::string_view text, T& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && ec == std::errc{} && end == text.data() + text.size();
}

/// An example's arguments, read in order:
///
///   iksph::examples::arguments args("kirsch_hole", usage, argc, argv);
///   while (args.next()) {
///     if (args.is_help()) return args.help();
///     if (args.is("--convergence")) {
///       convergence = true;
///     } else if (args.is("--resolution")) {
///       const auto v = args.value();
///       if (!iksph::examples::parse_number(v, n) || n < 4 || n > 32)
///         return args.bad("--resolution '" + std::string(v) + "' is not an integer in [4, 32]");
///     } else {
///       return args.unknown("--resolution, --convergence, --help");
///     }
///   }
///
/// Messages go to stderr as "<program>: <what>", then the usage; the return values of help(),
/// bad() and unknown() are main's exit status (0, 2, 2).
class arguments {
 public:
  arguments(const char* program, const char* usage, int argc, char** argv)
      : program_(program), usage_(usage), argc_(argc), argv_(argv) {}

  /// Moves to the next argument; false after the last.
  bool next() { return ++i_ < argc_; }
  /// The current argument.
  [[nodiscard]] std::string_view current() const {
    return i_ > 0 && i_ < argc_ ? std::string_view(argv_[i_]) : std::string_view();
  }
  /// Whether the current argument is `name`.
  [[nodiscard]] bool is(std::string_view name) const { return current() == name; }
  /// Whether the current argument is --help or -h.
  [[nodiscard]] bool is_help() const { return is("--help") || is("-h"); }
  /// The value of the current option: the next argument, consumed; "" after the last.
  std::string_view value() { return i_ + 1 < argc_ ? std::string_view(argv_[++i_]) : ""; }

  /// Prints the usage to stdout; returns 0.
  int help() const {
    std::printf("%s", usage_);
    return 0;
  }
  /// Prints "<program>: <what>" and the usage to stderr; returns 2.
  int bad(const std::string& what) const {
    std::fprintf(stderr, "%s: %s\n%s", program_, what.c_str(), usage_);
    return 2;
  }
  /// Reads the next argument (the current option's value) into x, which must be a number in
  /// (lo, hi]: 0, else bad("<name> '<value>' is not a number <range>") (2); `range` says the
  /// interval in words, e.g. "in (0, 5]".
  int number(double& x, double lo, double hi, const std::string& name, const std::string& range) {
    const auto v = value();
    return parse_number(v, x) && x > lo && x <= hi
               ? 0
               : bad(name + " '" + std::string(v) + "' is not a number " + range);
  }
  /// bad("unknown argument '<current>' (allowed: <allowed>)").
  int unknown(const std::string& allowed) const {
    return bad("unknown argument '" + std::string(current()) + "' (allowed: " + allowed + ")");
  }

 private:
  const char* program_;
  const char* usage_;
  int argc_;
  char** argv_;
  int i_ = 0;
};

/// The folder the examples write into, created: $IKSPH_RESULTS_DIR, else "results".
inline std::filesystem::path results_dir() {
  const char* env = std::getenv("IKSPH_RESULTS_DIR");
  const std::filesystem::path dir = env && *env ? env : "results";
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace iksph::examples
