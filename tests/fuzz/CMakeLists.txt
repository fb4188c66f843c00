hatch_test(fuzz_corpus_test SOURCES fuzz_corpus_test.cpp LIBS hatch_fuzz_entries)
target_compile_definitions(fuzz_corpus_test PRIVATE HATCH_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz_corpus")
