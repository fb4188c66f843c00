find_package(tomlplusplus 3 REQUIRED CONFIG)  # Debian's libtomlplusplus-dev, header-only (tone maps)
hatch_module(illustrate SOURCES
  cross_field.cpp tone.cpp stroke_visibility.cpp strokes.cpp drawing_grid.cpp
  paper_strokes.cpp hatch_lines.cpp normal_bound.cpp page_ink.cpp illustrate.cpp parts.cpp tone_map.cpp
  cast_shadow.cpp
  DEPS hatch_core hatch_mesh hatch_geometry hatch_draw hatch_view hatch_sph nanoflann::nanoflann OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus)
