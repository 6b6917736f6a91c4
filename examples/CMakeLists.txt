# Every examples/*.cpp is one program of the same name (small: typedefs, read input, one call,
# write output). Optional libraries are linked where found.
# The longest to compile are defined first (Ninja starts the units it may build in the order they
# are defined; these four use the whole pipeline), the others follow in name order.
# PCP_EXAMPLE_PROGRAMS: the examples/*.cpp to build (top-level CMakeLists.txt).
set(_pcp_examples)
foreach(_name polycube_morph transfer_texture polycube_map generate_meshes ${PCP_EXAMPLE_PROGRAMS})
  if(_name IN_LIST PCP_EXAMPLE_PROGRAMS AND NOT _name IN_LIST _pcp_examples)
    list(APPEND _pcp_examples ${_name})
  endif()
endforeach()
foreach(_name IN LISTS _pcp_examples)
  set(_src "${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cpp")
  pcp_add_program(${_name} ${_src})
  if(TARGET TinyGLTF::TinyGLTF)
    target_link_libraries(${_name} PRIVATE TinyGLTF::TinyGLTF)
  endif()
  if(TARGET nlohmann_json::nlohmann_json)
    target_link_libraries(${_name} PRIVATE nlohmann_json::nlohmann_json)
  endif()
endforeach()

# The project's own meshes (implicit surfaces meshed with CGAL Mesh_3), written at build time.
if(TARGET generate_meshes)
  set(_pcp_generated_stamp "${PCP_GENERATED_DIR}/.stamp")
  add_custom_command(OUTPUT ${_pcp_generated_stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PCP_GENERATED_DIR}
    COMMAND generate_meshes --out ${PCP_GENERATED_DIR}
    COMMAND ${CMAKE_COMMAND} -E touch ${_pcp_generated_stamp}
    DEPENDS generate_meshes
    COMMENT "Generating the embedded meshes in ${PCP_GENERATED_DIR}")
  add_custom_target(generated_meshes ALL DEPENDS ${_pcp_generated_stamp})
endif()

# polycube_morph runs on the generated animal pair when given no mesh.
if(TARGET polycube_morph)
  target_compile_definitions(polycube_morph PRIVATE PCP_GENERATED_DIR="${PCP_GENERATED_DIR}")
endif()
