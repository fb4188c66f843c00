#include "progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace {

std::string clock(double seconds) {
  long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

size_t terminalWidth() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

}  // namespace

Console::Console(bool verbose, bool progress) : verbose_(verbose), progress_(progress && ::isatty(STDERR_FILENO)) {}

void Console::line(const std::string& text) {
  if (shown_) std::cerr << "\r\x1b[K";
  std::cerr << text << "\n";
  if (shown_) std::cerr << last_;
  std::cerr.flush();
}

void Console::info(const std::string& m) {
  if (!verbose_) return;
  std::lock_guard lock(mutex_);
  line("hatch: " + m);
}

void Console::warn(const std::string& m) {
  std::lock_guard lock(mutex_);
  line("hatch: warning: " + m);
}

void Console::error(const std::string& m) {
  std::lock_guard lock(mutex_);
  line("hatch: " + m);
}

void Console::progress(int done, int total, const std::string& name, const std::string& stage) {
  if (!progress_) return;
  std::lock_guard lock(mutex_);
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string text = "hatch: " + std::to_string(std::min(done + 1, total)) + "/" + std::to_string(total) + " " + name +
                     ": " + stage + ", " + clock(elapsed) + " elapsed";
  if (done > 0) text += ", ETA " + clock(elapsed / done * (total - done));
  if (text.size() >= terminalWidth()) text.resize(terminalWidth() - 1);
  last_ = text;
  shown_ = true;
  std::cerr << "\r\x1b[K" << text << std::flush;
}

void Console::clearProgress() {
  std::lock_guard lock(mutex_);
  if (shown_) std::cerr << "\r\x1b[K" << std::flush;
  shown_ = false;
}
