hatch_test(geometry_test INTERNALS
  SOURCES triangle_index_test.cpp surface_tracker_test.cpp pruned_queries_test.cpp
  LIBS hatch_geometry OpenMP::OpenMP_CXX)
