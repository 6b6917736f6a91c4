# Polycube map stage (issue 5 items 2, 3): the map, its certificate, inverse evaluation, robustness.
pcp_add_gtest(test_polycube_map
  ${CMAKE_CURRENT_SOURCE_DIR}/polycube_map/test_polycube_map.cpp)
