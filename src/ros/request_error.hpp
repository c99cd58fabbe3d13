#pragma once
// A request the node refuses: the armada/ErrorCodes value to answer with, and the message
// (source, field, what is wrong) that goes with it.
#include <armada/ErrorCodes.h>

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

}  // namespace armada_ros
