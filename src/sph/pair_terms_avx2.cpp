// The pair loops built for AVX2 (8 floats a vector), without FMA so that every result
// equals the generic copy's bit for bit. Only called when the processor has AVX2.
#define HATCH_PAIR_ISA avx2
#include "pair_terms.h"
