#pragma once
// Test helpers for malformed-input tests: a scratch directory that cleans up after itself, text
// edits that refuse to silently do nothing, and an assertion on armada::Error messages.
#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <vector>

#include "armada/common/error.hpp"

namespace armada_test {

// A fresh directory under $TMPDIR (or /tmp), removed with everything in it on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  // Writes `content` to path()/relative (creating parent folders) and returns the full path.
  std::string write(const std::string& relative, const std::string& content) const;

 private:
  std::string path_;
};

// Whole file as text; throws std::runtime_error if it cannot be read.
std::string read_text(const std::string& path);

// `text` with the first occurrence of `from` replaced by `to`. Throws std::runtime_error if
// `from` does not occur, so a stale edit makes the test fail instead of testing nothing.
std::string replace_once(std::string text, const std::string& from, const std::string& to);

// Succeeds if `f` throws armada::Error and what() contains every string in `parts`.
template <class F>
::testing::AssertionResult throws_error_mentioning(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const armada::Error& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      if (msg.find(p) == std::string::npos)
        return ::testing::AssertionFailure()
               << "armada::Error message \"" << msg << "\" does not mention \"" << p << "\"";
    return ::testing::AssertionSuccess() << msg;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-armada exception: " << e.what();
  } catch (...) {
    return ::testing::AssertionFailure() << "threw something that is not a std::exception";
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace armada_test
