#pragma once
// A request the node refuses: the armada/ErrorCodes value to answer with, and the message
// (source, field, what is wrong) that goes with it.
#include <armada/ErrorCodes.h>

#include <exception>
#include <string>

#include "armada/common/error.hpp"

namespace armada_ros {

class RequestError : public armada::Error {
 public:
  RequestError(int code, const std::string& source, const std::string& field,
               const std::string& message)
      : armada::Error(source, field, message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

// Inside a catch block: the code and message for the exception being handled. A RequestError
// brings its own code; the core's armada::Error (its validation of scenes and states) gets
// `core_error`; anything else is an internal FAILURE.
inline int current_error(int core_error, std::string& message) {
  try {
    throw;
  } catch (const RequestError& e) {
    message = e.what();
    return e.code();
  } catch (const armada::Error& e) {
    message = e.what();
    return core_error;
  } catch (const std::exception& e) {
    message = std::string("internal error: ") + e.what();
  } catch (...) {
    message = "internal error";
  }
  return armada::ErrorCodes::FAILURE;
}

}  // namespace armada_ros
