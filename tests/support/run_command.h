#pragma once
// Runs a command line through the shell for the real-binary tests: exit code,
// stdout and stderr (captured through files in `dir`).

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hatch::test {

struct CommandRun {
  int code = -1;  // the exit code; -1 if killed by a signal
  std::string out, err;
};

inline std::string slurpFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline CommandRun runCommand(const std::string& command, const std::string& dir) {
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  const int status = std::system((command + " >" + out + " 2>" + err).c_str());
  CommandRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurpFile(out);
  r.err = slurpFile(err);
  return r;
}

// The hatch binary under test with `args`.
inline CommandRun runHatch(const std::string& args, const std::string& dir) {
  return runCommand(std::string(HATCH_BINARY) + " " + args, dir);
}

}  // namespace hatch::test
