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

// Thrown when a result cannot be written (a folder that cannot be created, no permission, a full
// disk); the message names the path and the reason. The CLI maps it to exit 4 in every command.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// std::filesystem::create_directories, throwing OutputError naming `path` and the reason.
void createDirectories(const std::string& path);

}  // namespace ooe
