# Mapping a mesh onto a user polycube (issue 5 items 1 and 5, issue 6 item 3). Its own binary:
# it needs Polycube_map.h, which the polycube suite does not compile.
pcp_add_gtest(test_user_polycube
  ${CMAKE_CURRENT_SOURCE_DIR}/polycube/test_user_polycube.cpp)
