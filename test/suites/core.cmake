# Core: error types and test-support rules.
pcp_add_gtest(test_core ${CMAKE_CURRENT_SOURCE_DIR}/core/test_error.cpp)
