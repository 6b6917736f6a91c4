# Patch layouts (issue 7): compatible layouts of feature pairs on two polycubes with the same voxels.
pcp_add_gtest(test_layout
  ${CMAKE_CURRENT_SOURCE_DIR}/layout/test_patch_layout.cpp
)
