// The pair loops for any x86-64 (or other) processor: the baseline instruction set.
#define HATCH_PAIR_ISA generic
#include "pair_terms.h"

namespace hatch::detail::pairs {

const PairLoops& genericPairLoops() { return generic::loops; }

const PairLoops* avx2PairLoops() {
#if defined(HATCH_HAVE_AVX2_COPY)
  if (__builtin_cpu_supports("avx2")) return &avx2::loops;
#endif
  return nullptr;
}

const PairLoops* avx512PairLoops() {
#if defined(HATCH_HAVE_AVX2_COPY)
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) return &avx512::loops;
#endif
  return nullptr;
}

const PairLoops& pairLoops() {
  static const PairLoops* chosen =
      avx512PairLoops() ? avx512PairLoops() : (avx2PairLoops() ? avx2PairLoops() : &genericPairLoops());
  return *chosen;
}

}  // namespace hatch::detail::pairs
