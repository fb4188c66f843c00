hatch_test(cli_test SOURCES cli_test.cpp plotter_cli_test.cpp LIBS hatch_core)
add_dependencies(cli_test hatch)
hatch_test(batch_test SOURCES batch_test.cpp LIBS hatch_core)
add_dependencies(batch_test hatch)
