# Texture (issue 8): polycube texture atlas with seamless gutters, PNG I/O, procedural baking,
# splitting along squarelets, textured OBJ/MTL/PNG output, baking and applying through the
# polycube map and the cross map, the textured glTF morph. One binary.
pcp_add_gtest(test_texture
  ${CMAKE_CURRENT_SOURCE_DIR}/texture/test_texture_atlas.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/texture/test_texture_split_obj.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/texture/test_texture_transfer.cpp
)
pcp_gtest_target(_t test_texture)
if(TARGET TinyGLTF::TinyGLTF)
  target_link_libraries(${_t} PRIVATE TinyGLTF::TinyGLTF)
  target_compile_definitions(${_t} PRIVATE PCP_HAVE_TINYGLTF=1)
endif()
