#include "armada/common/json.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>

#include "armada/common/error.hpp"

namespace armada {
namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& source) : s_(text), source_(source) {}

  Json document() {
    Json v = value(0);
    skip_space();
    if (at_ < s_.size()) fail("unexpected text after the document");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    std::size_t line = 1, column = 1;
    for (std::size_t k = 0; k < at_ && k < s_.size(); ++k) {
      if (s_[k] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw Error(source_, "line " + std::to_string(line) + ", column " + std::to_string(column),
                what);
  }
  void skip_space() {
    while (at_ < s_.size() &&
           (s_[at_] == ' ' || s_[at_] == '\t' || s_[at_] == '\n' || s_[at_] == '\r'))
      ++at_;
  }
  bool take(char c) {
    skip_space();
    if (at_ < s_.size() && s_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail(std::string("expected '") + c + "'");
  }
  bool word(const char* w) {
    std::size_t n = 0;
    while (w[n]) ++n;
    if (s_.compare(at_, n, w) != 0) return false;
    at_ += n;
    return true;
  }

  Json value(int depth) {
    if (depth > kMaxJsonDepth) fail("nested deeper than " + std::to_string(kMaxJsonDepth));
    skip_space();
    if (at_ >= s_.size()) fail("unexpected end of input");
    Json v;
    const char c = s_[at_];
    if (c == '{') {
      ++at_;
      v.type = Json::Type::kObject;
      if (take('}')) return v;
      do {
        skip_space();
        if (at_ >= s_.size() || s_[at_] != '"') fail("expected a member name");
        std::string key = text();
        expect(':');
        v.object.emplace_back(std::move(key), value(depth + 1));
      } while (take(','));
      expect('}');
    } else if (c == '[') {
      ++at_;
      v.type = Json::Type::kArray;
      if (take(']')) return v;
      do v.array.push_back(value(depth + 1));
      while (take(','));
      expect(']');
    } else if (c == '"') {
      v.type = Json::Type::kString;
      v.string = text();
    } else if (word("true")) {
      v.type = Json::Type::kBool;
      v.boolean = true;
    } else if (word("false")) {
      v.type = Json::Type::kBool;
    } else if (word("null")) {
      v.type = Json::Type::kNull;
    } else {
      v.type = Json::Type::kNumber;
      v.number = number();
    }
    return v;
  }

  double number() {
    const std::size_t start = at_;
    while (at_ < s_.size() && at_ - start < 64 &&
           (std::isdigit(static_cast<unsigned char>(s_[at_])) || s_[at_] == '-' ||
            s_[at_] == '+' || s_[at_] == '.' || s_[at_] == 'e' || s_[at_] == 'E'))
      ++at_;
    if (at_ == start) fail("expected a value");
    const std::string token = s_.substr(start, at_ - start);
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (*end != '\0') {
      at_ = start;
      fail("'" + token + "' is not a number");
    }
    return x;
  }

  std::string text() {
    ++at_;  // the opening quote
    std::string out;
    while (true) {
      if (at_ >= s_.size()) fail("unterminated string");
      const char c = s_[at_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= s_.size()) fail("unterminated string");
      const char e = s_[at_++];
      switch (e) {
        case '"': case '\\': case '/': out += e; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          if (at_ + 4 > s_.size()) fail("short \\u escape");
          const std::string hex = s_.substr(at_, 4);
          char* end = nullptr;
          const long code = std::strtol(hex.c_str(), &end, 16);
          if (*end != '\0') fail("bad \\u escape");
          if (code >= 0x80) fail("only ASCII \\u escapes are supported");
          out += static_cast<char>(code);
          at_ += 4;
          break;
        }
        default: fail(std::string("unknown escape \\") + e);
      }
    }
  }

  const std::string& s_;
  const std::string& source_;
  std::size_t at_ = 0;
};

}  // namespace

const Json* Json::find(const std::string& key) const {
  for (const auto& [k, v] : object)
    if (k == key) return &v;
  return nullptr;
}

Json parse_json(const std::string& text, const std::string& source) {
  if (text.size() > kMaxJsonBytes)
    throw Error(source, "", "larger than " + std::to_string(kMaxJsonBytes >> 20) + " MB");
  return Parser(text, source).document();
}

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace armada
