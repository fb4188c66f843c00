hatch_test(seed_test INTERNALS SOURCES seed_test.cpp LIBS hatch_seed OpenMP::OpenMP_CXX)
