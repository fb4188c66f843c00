hatch_module(sph
  SOURCES
    kernel.cpp
    neighbours.cpp
    euler_equations.cpp
    pair_terms_generic.cpp
    collision.cpp
    sph_normal.cpp
    solver.cpp
    projected_gravity.cpp
    curvature_field.cpp
  DEPS hatch_core hatch_mesh hatch_geometry nanoflann::nanoflann OpenMP::OpenMP_CXX)
# Lets the pair loops vectorise without changing any result: sqrt never sets errno here
# (arguments are sums of squares) and no code reads floating-point trap flags.
target_compile_options(hatch_sph PRIVATE -fno-math-errno -fno-trapping-math)
# The pair loops (pair_terms.h) never contract a * b + c into an FMA, so their results do
# not depend on the instruction set; on x86-64 they are built twice more, for AVX2 and
# for AVX-512VL at 256 bits, and the best the processor has is picked at run time.
set_source_files_properties(pair_terms_generic.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(hatch_sph PRIVATE pair_terms_avx2.cpp pair_terms_avx512.cpp)
  set_source_files_properties(pair_terms_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
  set_source_files_properties(pair_terms_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-mavx512f;-mavx512vl;-mprefer-vector-width=256;-mno-fma;-ffp-contract=off")
  target_compile_definitions(hatch_sph PRIVATE HATCH_HAVE_AVX2_COPY)
endif()
