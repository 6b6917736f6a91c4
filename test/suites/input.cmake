# Input stage: readers, defect codes, the check report, repairs, the corpus defect table.
pcp_add_gtest(test_input
  ${CMAKE_CURRENT_SOURCE_DIR}/input/test_input_formats.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/input/test_input_corpus.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/input/test_input_repairs.cpp)
pcp_gtest_target(_t test_input)
if(TARGET nlohmann_json::nlohmann_json)
  target_link_libraries(${_t} PRIVATE nlohmann_json::nlohmann_json)
endif()
# The check_mesh program: exit statuses, JSON, --repair, --output never overwriting a file.
if(check_mesh IN_LIST PCP_EXAMPLE_PROGRAMS)
  add_test(NAME check_mesh_cli
    COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:check_mesh> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
            -DMESHES=${PCP_MESH_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/check_mesh_cli
            -P ${CMAKE_CURRENT_SOURCE_DIR}/input/check_mesh_cli.cmake)
  set_tests_properties(check_mesh_cli PROPERTIES FIXTURES_REQUIRED pcp_programs)
endif()
