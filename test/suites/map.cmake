# Polycube map stage: distortion metrics and six-direction labeling (one binary).
pcp_add_gtest(test_map
  ${CMAKE_CURRENT_SOURCE_DIR}/map/test_distortion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/map/test_labeling.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/map/test_labeling_maps.cpp)
