hatch_module(draw SOURCES drawing.cpp paths.cpp DEPS hatch_core)
