hatch_module(draw SOURCES drawing.cpp paths.cpp point_index.cpp DEPS hatch_core)
