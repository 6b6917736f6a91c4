# Polycube_cross_param: polycube-based cross-parameterization and morphing (CGAL-style package).
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(Polycube_cross_param VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PCP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PCP_BUILD_EXAMPLES "Build the example programs" ON)
option(PCP_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark / timing drivers)" ON)
option(PCP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PCP_WITH_TETGEN "Enable the optional TetGen (AGPL-3.0) volumetric components" OFF)

# --- Test data: the real public meshes live outside the repository -------------------------
set(_pcp_default_mesh_dir "")
if(EXISTS "${PROJECT_SOURCE_DIR}/../shared/data/meshes")
  get_filename_component(_pcp_default_mesh_dir "${PROJECT_SOURCE_DIR}/../shared/data/meshes" ABSOLUTE)
endif()
set(PCP_MESH_DIR "${_pcp_default_mesh_dir}" CACHE PATH
    "Folder of the shared test meshes (the environment variable PCP_MESH_DIR overrides it at run time)")

# CTest first: CGAL's CMake files otherwise declare BUILD_TESTING with default OFF.
include(CTest)

# --- Dependencies ---------------------------------------------------------------------------
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)   # after CGAL: NO_MODULE gives Eigen3::Eigen
include(CGAL_Eigen3_support)
find_package(Boost 1.66 REQUIRED)
find_package(TinyGLTF CONFIG QUIET)
find_package(nlohmann_json 3 CONFIG QUIET)

add_library(Polycube_cross_param INTERFACE)
add_library(CGAL::Polycube_cross_param ALIAS Polycube_cross_param)
target_include_directories(Polycube_cross_param INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(Polycube_cross_param INTERFACE CGAL::CGAL CGAL::Eigen3_support Eigen3::Eigen Boost::boost)
if(EXISTS /usr/include/stb/stb_image_write.h)
  target_include_directories(Polycube_cross_param SYSTEM INTERFACE /usr/include/stb)
endif()
# Debian's libstb-dev also ships stb compiled (libstb.so): link it so that no program has to
# compile stb's implementation itself (Image_io.h; without it see internal/Stb_implementation.h).
find_library(PCP_STB_LIBRARY NAMES stb)
if(PCP_STB_LIBRARY)
  target_link_libraries(Polycube_cross_param INTERFACE ${PCP_STB_LIBRARY})
endif()

# Optional TetGen: Debian ships only the header and libtet.so, no CMake/pkg-config file.
if(PCP_WITH_TETGEN)
  find_path(TETGEN_INCLUDE_DIR tetgen.h)
  find_library(TETGEN_LIBRARY tet)
  if(NOT TETGEN_INCLUDE_DIR OR NOT TETGEN_LIBRARY)
    message(FATAL_ERROR "PCP_WITH_TETGEN=ON but tetgen.h / libtet were not found (apt-get install libtet1.5-dev)")
  endif()
  add_library(PCP::TetGen INTERFACE IMPORTED)
  set_target_properties(PCP::TetGen PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${TETGEN_LIBRARY}"
    INTERFACE_COMPILE_DEFINITIONS "TETLIBRARY")
endif()

# Warnings and sanitizers apply to our own targets only.
add_library(pcp_build_flags INTERFACE)
target_compile_options(pcp_build_flags INTERFACE -Wall -Wextra)
if(PCP_SANITIZE)
  target_compile_options(pcp_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(pcp_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# Precompiled third-party headers (CGAL, Eigen, Boost, GoogleTest): every program and test binary
# reuses one precompiled header, so that the CGAL headers are parsed once per build instead of
# once per translation unit. Only headers of the dependencies go in it (our own headers change
# often); turn it off with -DPCP_PRECOMPILED_HEADERS=OFF (e.g. with a compiler cache).
option(PCP_PRECOMPILED_HEADERS "Precompile the CGAL/Eigen/Boost headers shared by all targets" ON)
set(PCP_PCH_HEADERS
  <CGAL/Exact_predicates_inexact_constructions_kernel.h>
  <CGAL/Exact_predicates_exact_constructions_kernel.h>
  <CGAL/Surface_mesh.h>
  <CGAL/boost/graph/helpers.h>
  <CGAL/boost/graph/iterator.h>
  <CGAL/boost/graph/IO/polygon_mesh_io.h>
  <CGAL/Named_function_parameters.h>
  <CGAL/boost/graph/named_params_helper.h>
  <CGAL/AABB_tree.h>
  <CGAL/AABB_traits.h>
  <CGAL/AABB_triangle_primitive.h>
  <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
  <CGAL/Polygon_mesh_processing/locate.h>
  <Eigen/Dense>
  <Eigen/Sparse>
  <vector> <string> <map> <unordered_map> <algorithm> <functional> <memory> <sstream> <iostream>)
if(PCP_PRECOMPILED_HEADERS)
  # The target that owns the precompiled header: compiled with the flags of every user.
  if(NOT EXISTS "${PROJECT_BINARY_DIR}/pcp_pch.cpp") # written once: no rebuild at every configure
    file(WRITE "${PROJECT_BINARY_DIR}/pcp_pch.cpp" "// Owner of the shared precompiled header.\n")
  endif()
  add_library(pcp_pch OBJECT "${PROJECT_BINARY_DIR}/pcp_pch.cpp")
  target_link_libraries(pcp_pch PRIVATE Polycube_cross_param pcp_build_flags)
  target_compile_options(pcp_pch PRIVATE -Winvalid-pch)
  target_precompile_headers(pcp_pch PRIVATE ${PCP_PCH_HEADERS})
endif()

# Unity builds: the .cpp files of one test binary are compiled as one translation unit, so the
# pipeline templates and inline functions they share (all for CGAL::Surface_mesh<Epick::Point_3>)
# are instantiated and optimized once per binary instead of once per file. Every file must then
# keep its file-local helpers (anonymous namespace) distinct from those of the other files of its
# binary. Turn it off with -DPCP_UNITY_BUILD=OFF (e.g. to rebuild one edited test file alone).
option(PCP_UNITY_BUILD "Compile the sources of each test binary as one translation unit" ON)

# pcp_use_pch(target): the target reuses the shared precompiled header (when enabled).
function(pcp_use_pch name)
  if(PCP_PRECOMPILED_HEADERS)
    target_precompile_headers(${name} REUSE_FROM pcp_pch)
    target_compile_options(${name} PRIVATE -Winvalid-pch)
  endif()
endfunction()

# pcp_add_program(name source...): an example/tool executable using the package.
function(pcp_add_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Polycube_cross_param pcp_build_flags)
  pcp_use_pch(${name})
endfunction()

# Meshes generated by the project itself (embedded defaults and test inputs).
set(PCP_GENERATED_DIR "${PROJECT_BINARY_DIR}/generated_meshes")

# The example programs (one per examples/*.cpp), named before test/ is added (test/ refers to the
# programs its tests run or whose output they read). With PCP_EXAMPLES_FOR_TESTS_ONLY only those
# are built (the others compile in any build without it, e.g. scripts/example.sh).
option(PCP_EXAMPLES_FOR_TESTS_ONLY "Build only the example programs that the tests run or read" OFF)
set(PCP_TEST_PROGRAMS generate_meshes polycube_morph transfer_texture check_mesh make_polycube polycube_surface
  mesh_distortion polycube_map polycube_texture)
set(PCP_EXAMPLE_PROGRAMS)
if(PCP_BUILD_EXAMPLES)
  file(GLOB _pcp_example_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/*.cpp")
  foreach(_src IN LISTS _pcp_example_sources)
    get_filename_component(_name ${_src} NAME_WE)
    if(NOT PCP_EXAMPLES_FOR_TESTS_ONLY OR _name IN_LIST PCP_TEST_PROGRAMS)
      list(APPEND PCP_EXAMPLE_PROGRAMS ${_name})
    endif()
  endforeach()
endif()

# test/ before examples/: Ninja starts the translation units it may build in the order they are
# defined, and the grouped test binaries are the longest, so they start first and the short
# programs fill both cores at the end of the build.
if(PCP_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test)
endif()
if(PCP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PCP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
add_subdirectory(doc)
