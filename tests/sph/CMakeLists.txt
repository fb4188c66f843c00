hatch_test(sph_test
  SOURCES kernel_test.cpp interpolation_test.cpp solver_test.cpp baseline_test.cpp seeded_test.cpp neighbours_test.cpp
  LIBS hatch_sph hatch_seed OpenMP::OpenMP_CXX)
