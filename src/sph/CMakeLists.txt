hatch_module(sph
  SOURCES
    kernel.cpp
    neighbours.cpp
    euler_equations.cpp
    xsph.cpp
    collision.cpp
    sph_normal.cpp
    solver.cpp
    projected_gravity.cpp
    curvature_field.cpp
  DEPS hatch_core hatch_mesh hatch_geometry nanoflann::nanoflann OpenMP::OpenMP_CXX)
