hatch_module(render SOURCES render.cpp provenance.cpp limits.cpp
  DEPS hatch_core hatch_mesh hatch_geometry hatch_draw hatch_view hatch_seed hatch_sph hatch_illustrate hatch_output
       hatch_plot OpenMP::OpenMP_CXX)
target_compile_definitions(hatch_render PRIVATE HATCH_VERSION="${PROJECT_VERSION}")
