#include "toolchain/common/host_io.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace cocarry::hostio {

bool Range::contains(double v) const {
  if (!(lo_open ? v > lo : v >= lo)) return false;
  if (!(hi_open ? v < hi : v <= hi)) return false;
  return true;
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Range::describe() const {
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) return "any finite number";
  if (hi_inf) return (lo_open ? "> " : ">= ") + format_number(lo);
  if (lo_inf) return (hi_open ? "< " : "<= ") + format_number(hi);
  return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
}

namespace {

std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", u);
      q += b;
    } else {
      q += c;
    }
    if (q.size() > 60) {
      q += "...";
      break;
    }
  }
  return q + "'";
}

}  // namespace

bool check_number(double v, const Range& range, std::string& why) {
  if (!std::isfinite(v)) {
    why = format_number(v) + " is not a finite number";
    return false;
  }
  if (!range.contains(v)) {
    const std::string d = range.describe();
    why = format_number(v) + " is not " + (d[0] == '(' || d[0] == '[' ? "in " : "") + d;
    return false;
  }
  return true;
}

bool parse_number(const std::string& text, const Range& range, double& out, std::string& why) {
  if (text.empty()) {
    why = "empty value, expected a number";
    return false;
  }
  if (std::isspace(static_cast<unsigned char>(text[0])) || std::memchr(text.data(), '\0', text.size()) != nullptr) {
    why = quoted(text) + " is not a number";
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') {
    why = quoted(text) + " is not a number";
    return false;
  }
  if (errno == ERANGE && std::isinf(v)) {
    why = quoted(text) + " is out of range of a double";
    return false;
  }
  if (!std::isfinite(v)) {
    why = quoted(text) + " is not a finite number";
    return false;
  }
  if (!check_number(v, range, why)) return false;
  out = v;
  return true;
}

bool parse_integer(const std::string& text, long long lo, long long hi, long long& out, std::string& why) {
  std::size_t i = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  bool digits = i < text.size();
  for (std::size_t k = i; k < text.size(); ++k) digits = digits && std::isdigit(static_cast<unsigned char>(text[k]));
  long long v = 0;
  if (digits) {
    errno = 0;
    char* end = nullptr;
    v = std::strtoll(text.c_str(), &end, 10);
    if (errno == ERANGE || *end != '\0') {
      why = quoted(text) + " is out of range of an integer";
      return false;
    }
  } else {
    double d = 0;
    if (!parse_number(text, Range::any(), d, why)) return false;
    if (d != std::floor(d)) {
      why = quoted(text) + " is not an integer";
      return false;
    }
    if (!(d >= -9.0e18 && d <= 9.0e18)) {
      why = quoted(text) + " is out of range of an integer";
      return false;
    }
    v = static_cast<long long>(d);
  }
  if (v < lo || v > hi) {
    why = std::to_string(v) + " is not in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    return false;
  }
  out = v;
  return true;
}

bool parse_number_list(const std::string& text, char sep, std::size_t count, const Range& range,
                       std::vector<double>& out, std::string& why) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  if (parts.size() != count) {
    why = quoted(text) + " is not " + std::to_string(count) + " numbers separated by '" + std::string(1, sep) + "'";
    return false;
  }
  std::vector<double> v(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::string w;
    if (!parse_number(parts[i], range, v[i], w)) {
      why = "item " + std::to_string(i + 1) + " of " + quoted(text) + ": " + w;
      return false;
    }
  }
  out = v;
  return true;
}

bool Options::next(std::string& arg) {
  if (i_ >= argc_) return false;
  arg = argv_[i_++];
  return true;
}

bool Options::value(const std::string& option, std::string& out) {
  if (i_ >= argc_) return fail(option + " needs a value");
  out = argv_[i_++];
  return true;
}

bool Options::number(const std::string& option, const Range& range, double& out) {
  std::string text, why;
  if (!value(option, text)) return false;
  if (!parse_number(text, range, out, why)) return fail(option + ": " + why);
  return true;
}

bool Options::integer(const std::string& option, long long lo, long long hi, long long& out) {
  std::string text, why;
  if (!value(option, text)) return false;
  if (!parse_integer(text, lo, hi, out, why)) return fail(option + ": " + why);
  return true;
}

bool Options::unknown(const std::string& arg) {
  if (!arg.empty() && arg[0] == '-') return fail("unknown option " + quoted(arg));
  return fail("unexpected argument " + quoted(arg));
}

bool Options::fail(const std::string& message) {
  if (error_.empty()) error_ = message;
  return false;
}

std::string json_number(double v, const char* fmt) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (u < 0x20 || u == 0x7f) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", u);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

bool check_input_file(const std::string& path, std::string& error, std::size_t max_bytes) {
  if (path.empty()) {
    error = "empty file name";
    return false;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    error = path + ": is a directory, expected a file";
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    error = path + ": is not a regular file (device, FIFO or socket)";
    return false;
  }
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    error = path + ": larger than " + std::to_string(max_bytes) + " bytes";
    return false;
  }
  return true;
}

bool read_text_file(const std::string& path, std::string& out, std::string& error, std::size_t max_bytes) {
  if (!check_input_file(path, error, max_bytes)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  std::string text;
  char buf[65536];
  while (in) {
    in.read(buf, sizeof buf);
    const std::size_t n = static_cast<std::size_t>(in.gcount());
    if (text.size() + n > max_bytes) {  // the file grew after stat()
      error = path + ": larger than " + std::to_string(max_bytes) + " bytes";
      return false;
    }
    text.append(buf, n);
  }
  if (in.bad()) {
    error = path + ": read error";
    return false;
  }
  out = std::move(text);
  return true;
}

bool prepare_output_dir(const std::string& dir, std::string& error) {
  if (dir.empty()) {
    error = "empty output folder name";
    return false;
  }
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      error = dir + ": exists and is not a directory";
      return false;
    }
  } else {
    // mkdir -p
    std::string cur;
    for (std::size_t i = 0; i <= dir.size(); ++i) {
      if (i == dir.size() || dir[i] == '/') {
        if (!cur.empty() && ::stat(cur.c_str(), &st) != 0 && ::mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST) {
          error = dir + ": cannot create (" + std::strerror(errno) + ")";
          return false;
        }
      }
      if (i < dir.size()) cur += dir[i];
    }
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
      error = dir + ": cannot create (a part of the path is not a directory)";
      return false;
    }
  }
  // Prove it writable: access(W_OK) is not enough (read-only mounts, ACLs), create a file.
  const std::string probe = dir + "/.cocarry-write-test-" + std::to_string(::getpid());
  FILE* f = std::fopen(probe.c_str(), "w");
  if (f == nullptr) {
    error = dir + ": not writable (" + std::strerror(errno) + ")";
    return false;
  }
  std::fclose(f);
  std::remove(probe.c_str());
  return true;
}

bool check_output_file(const std::string& path, std::string& error) {
  if (path.empty()) {
    error = "empty output file name";
    return false;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    error = path + ": is a directory, expected a file name";
    return false;
  }
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    error = path + ": folder " + dir + " does not exist";
    return false;
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    error = path + ": folder " + dir + " is not writable (" + std::strerror(errno) + ")";
    return false;
  }
  return true;
}

}  // namespace cocarry::hostio
