# Texture (issue 8): polycube texture atlas with seamless gutters, PNG I/O, procedural baking,
# splitting along squarelets, textured OBJ/MTL/PNG output. One binary.
pcp_add_gtest(test_texture
  ${CMAKE_CURRENT_SOURCE_DIR}/texture/test_texture_atlas.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/texture/test_texture_split_obj.cpp
)
