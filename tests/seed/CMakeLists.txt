hatch_test(seed_test SOURCES seed_test.cpp LIBS hatch_seed OpenMP::OpenMP_CXX)
