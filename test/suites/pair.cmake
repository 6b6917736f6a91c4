# One polycube structure for a pair and the cross map (issue 6 item 3).
pcp_add_gtest(test_pair
  ${CMAKE_CURRENT_SOURCE_DIR}/pair/test_pair.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pair/test_cross_map.cpp)
