#pragma once
// The CLI's stderr: messages (one line each) and, on a terminal, one progress line
// that rewrites itself ("hatch: 3/12 bunny: view 2/8, 0:41 elapsed, ETA 1:52") and
// is cleared at the end. Nothing of the progress line when stderr is not a terminal
// or with --quiet. Thread-safe; also the library's Logger.

#include <chrono>
#include <mutex>
#include <string>

#include "hatch/core/log.h"

class Console : public hatch::Logger {
 public:
  Console(bool verbose, bool progress);  // progress: wanted (it still needs a terminal)
  ~Console() override { clearProgress(); }

  void info(const std::string& m) override;
  void warn(const std::string& m) override;
  void error(const std::string& m);  // "hatch: " + m

  // Model `done` of `total` finished; `name` is at `stage` now.
  void progress(int done, int total, const std::string& name, const std::string& stage);
  void clearProgress();

 private:
  void line(const std::string& text);  // with the mutex held
  std::mutex mutex_;
  bool verbose_, progress_;
  bool shown_ = false;
  std::string last_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};
