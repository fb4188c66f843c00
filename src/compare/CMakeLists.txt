hatch_module(compare SOURCES compare.cpp plot_svg.cpp svg_geometry.cpp
  DEPS hatch_core hatch_output pugixml::pugixml PkgConfig::CAIRO)
