hatch_module(mesh
  SOURCES load.cpp scan_text.cpp scan_ply.cpp scan_stl.cpp openmesh_import.cpp triangulate.cpp weld.cpp
  DEPS hatch_core)
# OpenMesh stays private: no OpenMesh header appears in include/hatch/mesh.
target_link_libraries(hatch_mesh PRIVATE OpenMeshCore)
