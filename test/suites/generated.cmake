# Generated meshes: the implicit shapes written at build time by examples/generate_meshes
# (closed, manifold, intended genus, identical when regenerated) and the Implicit_shapes.h API.
pcp_add_gtest(test_generated ${CMAKE_CURRENT_SOURCE_DIR}/generated/test_generated.cpp)
