hatch_test(batch_job_test SOURCES job_test.cpp LIBS hatch_batch)
