#pragma once
// Host-side input and output helpers shared by the command-line tools (cocarry-sil, cocarry-wpg,
// cocarry-model, cocarry-qp) and their loaders (docs/build.md "Bad input"). Host only: strings,
// exceptions-free but allocating; never linked into fw/, solvers/ or boards/.
//
//   numbers  parse_number / parse_integer / parse_number_list: the whole text is one number (no
//            trailing characters, no empty text), finite (no nan / inf / overflow such as 1e999),
//            inside a Range. The message says what was wrong, the caller adds what it was for.
//   options  Options: walks argv; every error names the option ("--duration: 'abc' is not a number").
//   JSON     json_number (non-finite -> null), json_string (quotes, backslash, control characters
//            escaped): what a tool writes is always valid JSON (RFC 8259).
//   files    read_text_file: only regular files, at most max_bytes (a directory, a FIFO or
//            /dev/urandom is an error, never a hang or an allocation failure);
//            prepare_output_dir: creates the folder and proves it writable before any work starts.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace cocarry::hostio {

/// An interval for a number: [lo, hi] with either end optionally open. Infinite ends allowed
/// (the parsed number itself must always be finite).
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  static Range any() { return {}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  /// (0, hi]
  static Range positive(double hi = std::numeric_limits<double>::infinity()) { return {0.0, hi, true, false}; }
  /// [0, hi]
  static Range non_negative(double hi = std::numeric_limits<double>::infinity()) { return {0.0, hi, false, false}; }
  /// [-m, m]
  static Range magnitude(double m) { return {-m, m, false, false}; }

  bool contains(double v) const;
  /// "(0, 3600]", ">= 0", "> 0", "any finite number"...
  std::string describe() const;
};

/// Whole-text finite number in `range`. On failure returns false and sets `why` (e.g.
/// "'abc' is not a number", "'1e999' is out of range of a double", "'nan' is not finite",
/// "-1 is not in (0, 3600]"); `out` is left unchanged.
bool parse_number(const std::string& text, const Range& range, double& out, std::string& why);

/// Whole-text integer (decimal digits with an optional sign, or a number with no fractional part
/// such as 1e3) in [lo, hi].
bool parse_integer(const std::string& text, long long lo, long long hi, long long& out, std::string& why);

/// `count` numbers separated by `sep` ("fx,fy,fz"), each finite and in `range`.
bool parse_number_list(const std::string& text, char sep, std::size_t count, const Range& range,
                       std::vector<double>& out, std::string& why);

/// A finite double (from a loader that already has the value) inside `range`; sets `why` otherwise.
bool check_number(double v, const Range& range, std::string& why);

/// Formats a double for messages: "1e+300", "nan", "-inf", "0.25".
std::string format_number(double v);

/// argv walker for "tool [command] [--option value] [--flag]" command lines. Errors are one line
/// naming the option; the tool prints "<tool>: <error>" and its usage and exits with its usage status.
class Options {
 public:
  Options(int argc, char** argv, int first) : argc_(argc), argv_(argv), i_(first) {}
  /// Next argument, or false at the end.
  bool next(std::string& arg);
  /// The value after the option just read by next() ("--out DIR"); false and an error when missing.
  bool value(const std::string& option, std::string& out);
  /// The value after the option, as a finite number in `range`.
  bool number(const std::string& option, const Range& range, double& out);
  /// The value after the option, as an integer in [lo, hi].
  bool integer(const std::string& option, long long lo, long long hi, long long& out);
  /// Records an error about `arg` ("unknown option '--x'") and returns false.
  bool unknown(const std::string& arg);
  /// Records an arbitrary usage error and returns false.
  bool fail(const std::string& message);
  const std::string& error() const { return error_; }

 private:
  int argc_;
  char** argv_;
  int i_;
  std::string error_;
};

/// JSON number with printf format `fmt` (e.g. "%.9g"), or `null` when not finite.
std::string json_number(double v, const char* fmt = "%.17g");
/// JSON string literal: "..." with ", \, and control characters (< 0x20, 0x7f) escaped.
std::string json_string(const std::string& s);

/// The default size bound of read_text_file: scenario, QP, robot and state files are far smaller.
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;  // 16 MiB

/// Reads a whole regular file of at most `max_bytes`. On failure returns false and sets `error` to
/// "PATH: is a directory" / "PATH: is not a regular file" / "PATH: cannot open (No such file ...)" /
/// "PATH: larger than N bytes".
bool read_text_file(const std::string& path, std::string& out, std::string& error,
                    std::size_t max_bytes = kMaxInputBytes);
/// The same checks without reading (for loaders that hand a path to a library, e.g. TinyXML).
bool check_input_file(const std::string& path, std::string& error, std::size_t max_bytes = kMaxInputBytes);

/// Creates `dir` (and parents) if needed and checks that a file can be created in it. On failure
/// returns false with "DIR: ..." (exists and is not a directory / cannot create / not writable).
bool prepare_output_dir(const std::string& dir, std::string& error);
/// Checks that `path` can be written (its folder exists and is writable, `path` is not a folder).
bool check_output_file(const std::string& path, std::string& error);

}  // namespace cocarry::hostio
