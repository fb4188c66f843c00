hatch_module(output SOURCES write.cpp svg_writer.cpp hpgl_writer.cpp cairo_writer.cpp atomic_file.cpp
  DEPS hatch_draw PkgConfig::CAIRO)
