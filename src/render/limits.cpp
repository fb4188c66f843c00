// Resource limits checked before a render allocates anything.

#include "hatch/render/limits.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "hatch/core/error.h"
#include "hatch/view/depth_buffer.h"

namespace hatch {
namespace {

std::string gigabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
  return buf;
}

}  // namespace

std::uint64_t availableMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  std::uint64_t bytes = pages > 0 && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize) : 0;
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");  // cgroup v2; "max" when unlimited
  unsigned long long limit = 0;
  if (cgroup >> limit && limit > 0 && (bytes == 0 || limit < bytes)) bytes = limit;
  return bytes;
}

void checkLimits(const RenderParams& p, double depthPixelsPerUnit) {
  const double memory = double(availableMemoryBytes());
  const double need = double(p.seed.particles) * kBytesPerParticle;
  if (memory > 0 && need > memory)
    throw Error(Error::Kind::Usage, "", "--particles " + std::to_string(p.seed.particles) + " needs about " +
                                            gigabytes(need) + " of memory, more than this machine's " + gigabytes(memory));
  const double cols = std::ceil(p.page.width * depthPixelsPerUnit), rows = std::ceil(p.page.height * depthPixelsPerUnit);
  if (!(cols * rows <= kMaxDepthBufferPixels)) {
    char what[160];
    std::snprintf(what, sizeof what, "--size: the page needs a %.0f x %.0f pixel depth buffer, more than the %.0f million "
                  "pixels allowed: use a smaller page", cols, rows, kMaxDepthBufferPixels / 1e6);
    throw Error(Error::Kind::Usage, "", what);
  }
}

}  // namespace hatch
