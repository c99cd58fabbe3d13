#pragma once
// Shared by the command-line tools: flag parsing and the one-line error convention.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace armada::cli {

class Args {
 public:
  // `flags` take no value; `options` take one.
  Args(int argc, char** argv, std::string tool, std::set<std::string> options,
       std::set<std::string> flags)
      : tool_(std::move(tool)) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "-h" || a == "--help") {
        help_ = true;
      } else if (flags.count(a)) {
        values_[a] = "1";
      } else if (options.count(a)) {
        if (i + 1 >= argc) fail("option " + a + " needs a value");
        values_[a] = argv[++i];
      } else {
        fail("unknown argument '" + a + "'");
      }
    }
  }
  bool help() const { return help_; }
  bool has(const std::string& k) const { return values_.count(k) != 0; }
  std::string get(const std::string& k, const std::string& fallback = "") const {
    auto it = values_.find(k);
    return it == values_.end() ? fallback : it->second;
  }
  std::string require(const std::string& k) const {
    if (!has(k)) fail("missing " + k);
    return get(k);
  }
  long integer(const std::string& k, long fallback) const {
    if (!has(k)) return fallback;
    char* end = nullptr;
    const std::string v = get(k);
    const long x = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || x <= 0) fail(k + " needs a positive integer, got '" + v + "'");
    return x;
  }
  [[noreturn]] void fail(const std::string& message) const {
    std::cerr << "armada " << tool_ << ": error: " << message << "\n";
    std::exit(2);
  }

 private:
  std::string tool_;
  std::map<std::string, std::string> values_;
  bool help_ = false;
};

// A whole file; fails the command when it cannot be read.
inline std::string read_text(const Args& args, const std::string& path) {
  std::ifstream in(path);
  if (!in) args.fail(path + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace armada::cli
