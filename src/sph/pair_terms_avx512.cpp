// The pair loops built for AVX-512VL at 256 bits (8 floats a vector, as the AVX2 copy, but
// with 32 vector registers: fewer spills), without FMA so that every result equals the
// generic copy's bit for bit. Only called when the processor has AVX-512F and VL.
#define HATCH_PAIR_ISA avx512
#include "pair_terms.h"
