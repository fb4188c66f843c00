hatch_test(mesh_test SOURCES load_test.cpp load_errors_test.cpp load_models_test.cpp weld_test.cpp fuzz_test.cpp
  parts_test.cpp LIBS hatch_mesh OpenMP::OpenMP_CXX)
