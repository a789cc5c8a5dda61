#pragma once
// Outcomes as values: a code and a message. Exceptions are for bad input at the edges only.

#include <stdexcept>
#include <string>
#include <utility>

namespace ooe {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // Bad input: a file, a field, a value.
  kNotFound,         // A file or an entry that should exist does not.
  kFailedPrecondition,
  kInternal,  // A bug or an unexpected library failure.
};

class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status Ok() { return {}; }
  static Status Invalid(std::string m) { return {StatusCode::kInvalidArgument, std::move(m)}; }
  static Status NotFound(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
  static Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  std::string toString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// Thrown at the edges (file loaders, command line) for bad user input; the CLI maps it to exit 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace ooe
