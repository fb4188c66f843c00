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
# Lets the pair loops vectorise without changing any result: sqrt never sets errno here
# (arguments are sums of squares) and no code reads floating-point trap flags.
target_compile_options(hatch_sph PRIVATE -fno-math-errno -fno-trapping-math)
