#include "common/status.h"

namespace ooe {

std::string Status::toString() const {
  switch (code_) {
    case StatusCode::kOk:
      return "ok";
    case StatusCode::kInvalidArgument:
      return "invalid argument: " + message_;
    case StatusCode::kNotFound:
      return "not found: " + message_;
    case StatusCode::kFailedPrecondition:
      return "failed precondition: " + message_;
    case StatusCode::kInternal:
      return "internal: " + message_;
  }
  return message_;
}

}  // namespace ooe
