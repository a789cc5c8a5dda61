#include "ooe/common/status.h"

#include <filesystem>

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

void createDirectories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw OutputError(path + ": cannot create folder: " + ec.message());
  if (!std::filesystem::is_directory(path, ec))
    throw OutputError(path + ": cannot create folder: a file of that name exists");
}

}  // namespace ooe
