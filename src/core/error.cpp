#include "hatch/core/error.h"

namespace hatch {

std::string formatMessage(const std::string& file, const std::string& cause, long line, std::int64_t offset) {
  std::string where = file;
  if (!where.empty()) {
    if (line > 0) {
      where += ":" + std::to_string(line);
    } else if (offset >= 0) {
      where += ": byte " + std::to_string(offset);
    }
    where += ": ";
  }
  return where + cause;
}

Error::Error(Kind kind, std::string file, std::string cause, long line, std::int64_t offset)
    : std::runtime_error(formatMessage(file, cause, line, offset)),
      kind_(kind),
      file_(std::move(file)),
      cause_(std::move(cause)),
      line_(line),
      offset_(offset) {}

}  // namespace hatch
