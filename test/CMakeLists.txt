# GoogleTest suites. CGAL translation units cost 10-30 s each, so tests are grouped into a few
# binaries (one per stage), each made of a handful of .cpp files.
find_package(GTest REQUIRED)
include(GoogleTest)

# pcp_add_gtest(name source...): one GoogleTest binary, every TEST registered with ctest.
# A test that calls GTEST_SKIP (e.g. PCP_MESH_DIR absent outside CI) is reported as skipped.
function(pcp_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Polycube_cross_param pcp_build_flags GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  pcp_use_pch(${name})
  if(PCP_UNITY_BUILD)
    # One translation unit per binary (UNITY_BUILD_BATCH_SIZE 0: no batching).
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    # GCC warns about a test fixture deriving from a type in an anonymous namespace when the
    # fixture lies in an included file, which every .cpp is in a unity build.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${name} PRIVATE -Wno-subobject-linkage)
    endif()
  endif()
  target_compile_definitions(${name} PRIVATE
    PCP_MESH_DIR_DEFAULT="${PCP_MESH_DIR}"
    PCP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PCP_GENERATED_DIR="${PCP_GENERATED_DIR}"
    PCP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(TARGET generated_meshes)
    add_dependencies(${name} generated_meshes)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" TIMEOUT 900)
endfunction()

# Each suite's sources are listed in its own file so that stages can grow independently.
file(GLOB _pcp_suite_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/suites/*.cmake")
foreach(_f IN LISTS _pcp_suite_files)
  include(${_f})
endforeach()

# Longest tests first under ctest -j (their measured seconds as COST). Appended after every
# suite's gtest_discover_tests, so ctest reads it once the discovered tests exist.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${PROJECT_SOURCE_DIR}/cmake/pcp_test_costs.cmake")
