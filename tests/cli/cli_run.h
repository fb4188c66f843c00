#pragma once
// Running the real `hatch` binary from a test: exit code, stdout, stderr.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace hatch::test {

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs hatch with `args` through the shell; captures stdout and stderr through files in `dir`.
inline CliRun hatch(const std::string& args, const std::string& dir) {
  std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  std::string cmd = std::string(HATCH_BINARY) + " " + args + " >" + out + " 2>" + err;
  int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

inline void writeText(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

// An SVG without its recorded command line (the only part that names the options).
inline std::string svgBody(const std::string& svg) {
  return std::regex_replace(svg, std::regex("<desc>[^<]*</desc>"), "");
}

}  // namespace hatch::test
