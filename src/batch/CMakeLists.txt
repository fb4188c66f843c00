hatch_module(batch SOURCES job.cpp runner.cpp work_list.cpp DEPS hatch_render)
target_compile_definitions(hatch_batch PRIVATE HATCH_VERSION="${PROJECT_VERSION}")
