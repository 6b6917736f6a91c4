# Patch layouts (issue 7): compatible layouts of feature pairs on two polycubes with the same voxels,
# and the feature-constrained cross map built on them.
pcp_add_gtest(test_layout
  ${CMAKE_CURRENT_SOURCE_DIR}/layout/test_patch_layout.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/layout/test_feature_cross_map.cpp
)
