// Helpers shared by the GoogleTest suites: where the test meshes are, and skip-or-fail rules.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PCP_TEST_SUPPORT_H
#define PCP_TEST_SUPPORT_H

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace pcp_test {

// PCP_MESH_DIR from the environment, else the CMake cache value; empty when neither exists.
inline std::filesystem::path mesh_dir()
{
  if(const char* env = std::getenv("PCP_MESH_DIR"); env != nullptr && *env != '\0')
    return env;
  return PCP_MESH_DIR_DEFAULT;
}

inline bool in_ci()
{
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

inline bool has_mesh_dir()
{
  const std::filesystem::path d = mesh_dir();
  return !d.empty() && std::filesystem::is_directory(d);
}

// Path of a shared mesh; "" when the folder is missing.
inline std::string shared_mesh(const std::string& name) { return (mesh_dir() / name).string(); }

// Folder of the meshes the project generates at build time (examples/generate_meshes).
inline std::filesystem::path generated_dir() { return PCP_GENERATED_DIR; }
inline std::string generated_mesh(const std::string& name) { return (generated_dir() / name).string(); }

// Small hand-written files kept in the repository (test/data).
inline std::string test_data(const std::string& name)
{
  return (std::filesystem::path(PCP_TEST_DATA_DIR) / name).string();
}

} // namespace pcp_test

// Use at the top of a test that needs the shared meshes: skipped when absent, failed in CI.
#define PCP_REQUIRE_MESH_DIR()                                                                 \
  do {                                                                                         \
    if(!pcp_test::has_mesh_dir()) {                                                            \
      if(pcp_test::in_ci())                                                                    \
        FAIL() << "PCP_MESH_DIR (" << pcp_test::mesh_dir() << ") is missing and CI=true";      \
      GTEST_SKIP() << "PCP_MESH_DIR (" << pcp_test::mesh_dir() << ") is missing";              \
    }                                                                                          \
  } while(false)

#endif // PCP_TEST_SUPPORT_H
