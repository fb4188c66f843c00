hatch_test(core_test SOURCES json_test.cpp LIBS hatch_core)
