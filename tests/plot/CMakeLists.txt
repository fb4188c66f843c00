hatch_test(plot_test SOURCES plot_time_test.cpp plotter_test.cpp split_ink_test.cpp LIBS hatch_plot)
