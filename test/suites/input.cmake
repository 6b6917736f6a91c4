# Input stage: readers, defect codes, the check report, repairs, the corpus defect table.
pcp_add_gtest(test_input
  ${CMAKE_CURRENT_SOURCE_DIR}/input/test_input_formats.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/input/test_input_corpus.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/input/test_input_repairs.cpp)
if(TARGET nlohmann_json::nlohmann_json)
  target_link_libraries(test_input PRIVATE nlohmann_json::nlohmann_json)
endif()
