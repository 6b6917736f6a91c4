# Polycube (issue 4): voxel form, validation, file format, surface, structure; construction and fitting.
# One binary; each helper keeps its sources on their own lines.
pcp_add_gtest(test_polycube
  ${CMAKE_CURRENT_SOURCE_DIR}/polycube/test_polycube_core.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/polycube/test_polycube_surface.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/polycube/test_construction.cpp
)
