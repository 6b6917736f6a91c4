# The entry point CGAL::polycube_cross_parameterize() and the polycube_morph program (issue 6
# items 1, 7, 9): identity and remeshed-copy pairs, input errors, program exit codes, report.json
# and morph.glb read back.
pcp_add_gtest(test_cross_param
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_param/test_entry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cross_param/test_program.cpp)
pcp_gtest_target(_t test_cross_param)
# The programs are built by the ctest fixture pcp_programs (test/CMakeLists.txt), not as
# target-level dependencies.
if(polycube_morph IN_LIST PCP_EXAMPLE_PROGRAMS)
  target_compile_definitions(${_t} PRIVATE PCP_POLYCUBE_MORPH="$<TARGET_FILE:polycube_morph>")
endif()
foreach(_p transfer_texture make_polycube polycube_surface mesh_distortion polycube_map polycube_texture)
  if(_p IN_LIST PCP_EXAMPLE_PROGRAMS)
    string(TOUPPER ${_p} _macro)
    target_compile_definitions(${_t} PRIVATE PCP_${_macro}="$<TARGET_FILE:${_p}>")
  endif()
endforeach()
if(TARGET TinyGLTF::TinyGLTF)
  target_link_libraries(${_t} PRIVATE TinyGLTF::TinyGLTF)
  target_compile_definitions(${_t} PRIVATE PCP_HAVE_TINYGLTF=1)
endif()
if(TARGET nlohmann_json::nlohmann_json)
  target_link_libraries(${_t} PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(${_t} PRIVATE PCP_HAVE_JSON=1)
endif()
