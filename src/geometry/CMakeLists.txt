hatch_module(geometry SOURCES triangle_index.cpp DEPS hatch_core)
