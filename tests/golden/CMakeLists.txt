hatch_test(golden_test SOURCES golden_test.cpp LIBS hatch_core)
add_dependencies(golden_test hatch)
target_compile_definitions(golden_test PRIVATE HATCH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                               HATCH_GOLDEN_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
