#include "hatch/core/error.h"

#include <sstream>

namespace hatch {

std::string formatMessage(const std::string& file, const std::string& cause, long line, std::int64_t offset) {
  if (file.empty()) return cause;
  std::ostringstream out;
  out << file;
  if (line > 0) {
    out << ':' << line;
  } else if (offset >= 0) {
    out << ": byte " << offset;
  }
  out << ": " << cause;
  return out.str();
}

Error::Error(Kind kind, std::string file, std::string cause, long line, std::int64_t offset)
    : std::runtime_error(formatMessage(file, cause, line, offset)),
      kind_(kind),
      file_(std::move(file)),
      cause_(std::move(cause)),
      line_(line),
      offset_(offset) {}

void usageError(const std::string& cause) { throw Error(Error::Kind::Usage, "", cause); }

}  // namespace hatch
