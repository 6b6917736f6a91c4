# Cross-parameterization tools (issue 6, the parts independent of the polycube map): feature
# file, alignment, shape interpolation and morph output (OFF frames, glTF), two-sided Hausdorff,
# compatible remeshing on the source polycube.
pcp_add_gtest(test_cross_tools
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_tools/test_features.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_tools/test_alignment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_tools/test_morph.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_tools/test_remeshing.cpp)
pcp_gtest_target(_t test_cross_tools)
if(TARGET TinyGLTF::TinyGLTF)
  target_link_libraries(${_t} PRIVATE TinyGLTF::TinyGLTF)
  target_compile_definitions(${_t} PRIVATE PCP_HAVE_TINYGLTF=1)
endif()
