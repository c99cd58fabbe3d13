#pragma once
// A small JSON reader for the project's own files (the TPG format): objects, arrays, numbers,
// strings (ASCII escapes), true, false, null. Input is bounded (size, nesting) so that a hostile
// file is refused cheaply; errors are armada::Error naming the source, line and column.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace armada {

struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Json> array;
  std::vector<std::pair<std::string, Json>> object;

  // The member named `key`, or nullptr (objects only).
  const Json* find(const std::string& key) const;
};

inline constexpr std::size_t kMaxJsonBytes = std::size_t{256} << 20;
inline constexpr int kMaxJsonDepth = 32;

Json parse_json(const std::string& text, const std::string& source);

// A string as a JSON string literal (quotes and escapes).
std::string json_quote(const std::string& s);

}  // namespace armada
