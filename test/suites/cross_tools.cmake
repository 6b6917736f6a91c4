# Cross-parameterization tools (issue 6, the parts independent of the polycube map): feature
# file, alignment, shape interpolation and morph output (OFF frames, glTF), two-sided Hausdorff,
# compatible remeshing on the source polycube.
pcp_add_gtest(test_cross_tools
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_tools/test_features.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_tools/test_alignment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_tools/test_morph.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_tools/test_remeshing.cpp)
if(TARGET TinyGLTF::TinyGLTF)
  target_link_libraries(test_cross_tools PRIVATE TinyGLTF::TinyGLTF)
  target_compile_definitions(test_cross_tools PRIVATE PCP_HAVE_TINYGLTF=1)
endif()
