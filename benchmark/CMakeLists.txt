# Benchmarks measure on the real meshes (PCP_MESH_DIR) and print tables; every
# benchmark/*.cpp is one driver. They are not run by ctest.
find_package(benchmark QUIET)
file(GLOB _pcp_benchmarks CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_src IN LISTS _pcp_benchmarks)
  get_filename_component(_name ${_src} NAME_WE)
  pcp_add_program(${_name} ${_src})
  target_compile_definitions(${_name} PRIVATE PCP_MESH_DIR_DEFAULT="${PCP_MESH_DIR}"
                                              PCP_GENERATED_DIR="${PCP_GENERATED_DIR}")
  if(TARGET benchmark::benchmark)
    target_link_libraries(${_name} PRIVATE benchmark::benchmark)
  endif()
  if(TARGET nlohmann_json::nlohmann_json)
    target_link_libraries(${_name} PRIVATE nlohmann_json::nlohmann_json)
  endif()
endforeach()

# pair_morph_table runs the polycube_morph program and reads its report.json.
if(TARGET pair_morph_table AND TARGET polycube_morph)
  add_dependencies(pair_morph_table polycube_morph)
  target_compile_definitions(pair_morph_table PRIVATE PCP_POLYCUBE_MORPH="$<TARGET_FILE:polycube_morph>")
endif()
