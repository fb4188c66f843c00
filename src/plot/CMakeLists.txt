find_package(tomlplusplus 3 REQUIRED CONFIG)  # Debian's libtomlplusplus-dev, header-only
hatch_module(plot SOURCES plotter.cpp plot_time.cpp split_ink.cpp DEPS hatch_draw PRIVATE tomlplusplus::tomlplusplus)
