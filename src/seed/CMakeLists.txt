hatch_module(seed SOURCES dart_throwing.cpp loop_refine.cpp sample_elimination.cpp seed.cpp
  DEPS hatch_core hatch_mesh hatch_geometry OpenSubdiv::osdCPU OpenMP::OpenMP_CXX)
