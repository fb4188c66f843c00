hatch_test(output_test SOURCES svg_test.cpp hpgl_test.cpp preview_test.cpp cairo_test.cpp atomic_test.cpp suite_test.cpp
  LIBS hatch_output hatch_view)
