hatch_test(compare_test SOURCES plot_svg_test.cpp compare_test.cpp LIBS hatch_compare)
target_compile_definitions(compare_test PRIVATE HATCH_COMPARE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
