hatch_module(core SOURCES error.cpp json.cpp)
