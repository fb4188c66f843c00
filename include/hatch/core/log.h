#pragma once
// Progress and warnings leave the library through this one interface; the CLI
// connects it to stderr. A null Logger* means silence.

#include <string>

namespace hatch {

class Logger {
 public:
  virtual ~Logger() = default;
  virtual void info(const std::string& message) = 0;
  virtual void warn(const std::string& message) = 0;
};

inline void logInfo(Logger* log, const std::string& m) { if (log) log->info(m); }
inline void logWarn(Logger* log, const std::string& m) { if (log) log->warn(m); }

}  // namespace hatch
