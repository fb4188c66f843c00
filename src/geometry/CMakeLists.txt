hatch_module(geometry SOURCES triangle_index.cpp surface_tracker.cpp DEPS hatch_core OpenMP::OpenMP_CXX)
