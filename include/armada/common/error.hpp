#pragma once
#include <stdexcept>
#include <string>

namespace armada {

// Every user-facing failure: names the file (or request) and the field that was wrong, so the
// one-line message a command prints is enough to fix the input.
class Error : public std::runtime_error {
 public:
  Error(const std::string& source, const std::string& field, const std::string& message)
      : std::runtime_error(compose(source, field, message)),
        source_(source),
        field_(field),
        detail_(message) {}
  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }
  const std::string& detail() const { return detail_; }

 private:
  static std::string compose(const std::string& s, const std::string& f, const std::string& m) {
    std::string out = s;
    if (!f.empty()) out += (out.empty() ? "" : ": ") + f;
    return out + ": " + m;
  }
  std::string source_, field_, detail_;
};

}  // namespace armada
