hatch_test(draw_test SOURCES paths_test.cpp LIBS hatch_draw)
