hatch_module(view SOURCES camera.cpp depth_buffer.cpp edge_map.cpp outline.cpp shading.cpp smooth_contour.cpp
             DEPS hatch_core hatch_mesh hatch_draw OpenMP::OpenMP_CXX)
