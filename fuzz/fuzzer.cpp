// One libFuzzer target (HATCH_FUZZ=ON, clang): HATCH_FUZZ_TARGET names the entry of
// entries.h it feeds ("obj", "off", "ply", "stl": the mesh readers; "svg", "options",
// "config", "plotter").

#include <cstdint>
#include <string>
#include <string_view>

#include "entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string_view target = HATCH_FUZZ_TARGET;
  if (target == "svg") {
    hatch::fuzz::svgInput(bytes);
  } else if (target == "options") {
    hatch::fuzz::optionsInput(bytes);
  } else if (target == "config") {
    hatch::fuzz::configInput(bytes);
  } else if (target == "plotter") {
    hatch::fuzz::plotterInput(bytes);
  } else {
    hatch::fuzz::meshInput("." + std::string(target), bytes);
  }
  return 0;
}
