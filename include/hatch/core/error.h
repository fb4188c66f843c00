#pragma once
// The library never prints and never exits: it throws hatch::Error.
// The CLI maps Error::Kind to the documented exit codes (README, "Exit codes").

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hatch {

class Error : public std::runtime_error {
 public:
  enum class Kind {
    Usage,    // invalid parameters or option combination (exit code 2)
    Input,    // the input file is missing, unreadable or malformed (exit code 1)
    Runtime,  // a stage failed, e.g. the solver blew up (exit code 1)
    Output,   // the output could not be written (exit code 1)
  };

  // `file` may be empty. `line` > 0 names a text line, `offset` >= 0 a byte offset.
  Error(Kind kind, std::string file, std::string cause, long line = 0, std::int64_t offset = -1);

  Kind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  const std::string& cause() const { return cause_; }
  long line() const { return line_; }
  std::int64_t offset() const { return offset_; }

 private:
  Kind kind_;
  std::string file_, cause_;
  long line_;
  std::int64_t offset_;
};

// Throws Error(Kind::Usage) with no file: invalid parameters, for every stage and the CLI.
[[noreturn]] void usageError(const std::string& cause);

// One line: "<file>:<line>: <cause>", "<file>: byte <offset>: <cause>", "<file>: <cause>" or "<cause>".
std::string formatMessage(const std::string& file, const std::string& cause, long line, std::int64_t offset);

}  // namespace hatch
