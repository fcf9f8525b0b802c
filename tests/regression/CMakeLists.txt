seaway_add_test(test_regression_outputs LABEL regression SOURCES test_regression_outputs.cpp LIBS seaway::kernels)
seaway_add_test(test_campaign_results_stream LABEL regression SOURCES test_campaign_results_stream.cpp LIBS seaway::engine)
seaway_add_test(test_campaign_cache LABEL regression SOURCES test_campaign_cache.cpp LIBS seaway::engine)
seaway_add_test(test_vessel_examples LABEL regression SOURCES test_vessel_examples.cpp)
