# GoogleTest suites. CGAL translation units cost 10-30 s each, so tests are grouped into a few
# binaries (one per stage), each made of a handful of .cpp files.
find_package(GTest REQUIRED)
include(GoogleTest)

# Grouped test binaries (option PCP_GROUPED_TESTS; scripts/test.sh, and so the CI, turns it on).
# Most of the compile time of a test binary that uses the pipeline (labeling, polycube map,
# pairing, cross map) is the pipeline's own inline code, compiled again in every binary: test_pair's
# two files took 129 and 132 s of CPU alone and 141 s as one unit. With the option, the stage
# binaries of a group below are compiled as one unity binary, so that code is compiled once for
# the group; the tests (names, sources, definitions) are the same. Off by default, so that working
# on one stage rebuilds only its own binary. All files of a group are one translation unit: their
# file-scope names (anonymous namespaces, `using` aliases) must differ across the whole group.
# Measured (CPU s, user + sys, under load 10-16): test_group_maps 264 s and 3.5 GB, where the three
# binaries took 114 + 152 + 96 = 362 s (test_map, test_pair, test_polycube_map; 2.1-3.3 GB each).
# Not grouped: test_user_polycube.cpp and test_labeling.cpp both define read_mesh().
option(PCP_GROUPED_TESTS "Compile the stage test binaries of a group as one unity binary (CI)" OFF)
set(PCP_TEST_GROUP_test_group_maps test_map test_polycube_map test_pair)
# The stages after the cross map, in two groups so that the two cores share the end of the build:
# the cross-parameterization tools and the layouts (no program needed), and the texture and the
# entry point with its programs (it waits for polycube_morph and transfer_texture). The eleven
# files as one unit compiled cleanly (a fresh clone at ba13ded: the whole CI 18 min 59 s, but one
# core idle for the last ~8 min while that unit compiled).
set(PCP_TEST_GROUP_test_group_tools test_cross_tools test_layout)
set(PCP_TEST_GROUP_test_group_entry test_texture test_cross_param)
set(PCP_TEST_GROUPS test_group_maps test_group_tools test_group_entry)

# What the tests read or run but do not link: the generated meshes (every test binary) and the
# programs that some tests run. They are not target-level dependencies of the test binaries, so
# that the test binaries compile while the programs do (the CI builds everything before ctest).
# Instead two ctest fixtures build them (a no-op after a full build; never both at once) before
# the tests that need them, so that `cmake --build build --target test_map && ctest --test-dir build -R Labeling`
# still works.
set(PCP_TESTS_RUNNING_PROGRAMS test_cross_param)   # stage binaries whose tests run the programs
if(generate_meshes IN_LIST PCP_EXAMPLE_PROGRAMS)   # the target generated_meshes
  add_test(NAME pcp_build_generated_meshes
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --config $<CONFIG> --target generated_meshes)
  set_tests_properties(pcp_build_generated_meshes PROPERTIES FIXTURES_SETUP pcp_generated_meshes
    RESOURCE_LOCK pcp_build_dir)
endif()
set(_pcp_programs)
foreach(_r IN LISTS PCP_TEST_PROGRAMS)
  if(_r IN_LIST PCP_EXAMPLE_PROGRAMS)
    list(APPEND _pcp_programs ${_r})
  endif()
endforeach()
if(generate_meshes IN_LIST _pcp_programs)
  list(TRANSFORM _pcp_programs REPLACE "^generate_meshes$" generated_meshes)   # the meshes too
endif()
if(_pcp_programs)   # the programs and the generated meshes
  add_test(NAME pcp_build_programs
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --config $<CONFIG> --target ${_pcp_programs})
  set_tests_properties(pcp_build_programs PROPERTIES FIXTURES_SETUP pcp_programs
    RESOURCE_LOCK pcp_build_dir)
endif()

# pcp_gtest_target(out name): the target that builds the stage binary `name` (its group with
# PCP_GROUPED_TESTS and unity builds on, else `name`). Use it for any setting added after
# pcp_add_gtest(name ...).
function(pcp_gtest_target out name)
  set(_t ${name})
  if(PCP_GROUPED_TESTS AND PCP_UNITY_BUILD)
    foreach(_g IN LISTS PCP_TEST_GROUPS)
      if(name IN_LIST PCP_TEST_GROUP_${_g})
        set(_t ${_g})
      endif()
    endforeach()
  endif()
  set(${out} ${_t} PARENT_SCOPE)
endfunction()

# pcp_add_gtest_binary(name): the GoogleTest binary `name` without sources, every TEST of it
# registered with ctest. A test that calls GTEST_SKIP (e.g. PCP_MESH_DIR absent outside CI) is
# reported as skipped.
function(pcp_add_gtest_binary name)
  add_executable(${name})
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
  set(_fixture pcp_generated_meshes)
  foreach(_s IN LISTS PCP_TESTS_RUNNING_PROGRAMS)
    pcp_gtest_target(_st ${_s})
    if(_st STREQUAL name)
      set(_fixture pcp_programs)   # builds the generated meshes too
    endif()
  endforeach()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" TIMEOUT 900 FIXTURES_REQUIRED ${_fixture})
endfunction()

# pcp_add_gtest(name source...): the sources of the stage binary `name` (with PCP_GROUPED_TESTS,
# of its group's binary).
function(pcp_add_gtest name)
  pcp_gtest_target(_t ${name})
  if(NOT TARGET ${_t})
    pcp_add_gtest_binary(${_t})
  endif()
  target_sources(${_t} PRIVATE ${ARGN})
endfunction()

# The group binaries first, in the order of PCP_TEST_GROUPS: the build tool starts the units it
# may build in the order they are defined, and these are the longest.
if(PCP_GROUPED_TESTS AND PCP_UNITY_BUILD)
  foreach(_g IN LISTS PCP_TEST_GROUPS)
    pcp_add_gtest_binary(${_g})
  endforeach()
endif()

# Each suite's sources are listed in its own file so that stages can grow independently.
file(GLOB _pcp_suite_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/suites/*.cmake")
foreach(_f IN LISTS _pcp_suite_files)
  include(${_f})
endforeach()

# Longest tests first under ctest -j (their measured seconds as COST). Appended after every
# suite's gtest_discover_tests, so ctest reads it once the discovered tests exist.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${PROJECT_SOURCE_DIR}/cmake/pcp_test_costs.cmake")
