// The regression corpus of the fuzzers: every input in tests/fuzz_corpus/TARGET/ once
// crashed, hung or leaked in the fuzz target TARGET (scripts/fuzz.sh). Each is replayed
// through the same entry (fuzz/entries.h) the fuzzer calls, so a fix that regresses
// fails here, in the normal suite, with any compiler; under HATCH_SANITIZE memory
// errors and leaks fail too.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "entries.h"

namespace hatch {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void feed(const std::string& target, std::string_view bytes) {
  if (target == "svg") return fuzz::svgInput(bytes);
  if (target == "options") return fuzz::optionsInput(bytes);
  if (target == "config") return fuzz::configInput(bytes);
  if (target == "plotter") return fuzz::plotterInput(bytes);
  fuzz::meshInput("." + target, bytes);
}

class FuzzCorpus : public testing::TestWithParam<std::string> {};

TEST_P(FuzzCorpus, EveryInputReturnsWithinAMinute) {
  const fs::path dir = fs::path(HATCH_FUZZ_CORPUS) / GetParam();
  int inputs = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const auto start = std::chrono::steady_clock::now();
    feed(GetParam(), slurp(entry.path()));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 60) << entry.path();
    ++inputs;
  }
  EXPECT_GT(inputs, 0) << dir << " is empty";
}

std::vector<std::string> targets() {
  std::vector<std::string> t;
  for (const auto& entry : fs::directory_iterator(HATCH_FUZZ_CORPUS))
    if (entry.is_directory()) t.push_back(entry.path().filename().string());
  std::sort(t.begin(), t.end());
  return t;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus, testing::ValuesIn(targets()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace hatch
