// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/polycube_cross_parameterize.h>

#include "test_support.h"

namespace pcp = CGAL::Polycube_cross_param;

TEST(Error, KindGivesExitStatus)
{
  const pcp::Error bad(pcp::Failure_kind::bad_input, "file.off: not closed");
  EXPECT_EQ(bad.exit_status(), 2);
  EXPECT_STREQ(bad.what(), "file.off: not closed");
  const pcp::Error failed(pcp::Failure_kind::method_failed, "no polycube found");
  EXPECT_EQ(failed.exit_status(), 3);
}

TEST(TestData, MeshDirPresentOrSkipped)
{
  PCP_REQUIRE_MESH_DIR();
  EXPECT_TRUE(std::filesystem::exists(pcp_test::shared_mesh("SOURCES.md")));
}
