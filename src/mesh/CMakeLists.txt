hatch_module(mesh
  SOURCES load.cpp parts.cpp scan_text.cpp scan_ply.cpp scan_stl.cpp triangulate.cpp weld.cpp
  DEPS hatch_core)
# The scanners parse numbers with fast_float (header-only).
target_link_libraries(hatch_mesh PRIVATE FastFloat::fast_float)
# The weld and bounds run their independent parts in parallel.
target_link_libraries(hatch_mesh PRIVATE OpenMP::OpenMP_CXX)
