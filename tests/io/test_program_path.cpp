// io::find_in_path: the first executable by that name in a PATH-like list.
#include <gtest/gtest.h>

#include "vibwalk/io/program_path.hpp"

using vibwalk::io::find_in_path;

TEST(ProgramPath, FindsTheFirstExecutableInTheList) {
  EXPECT_EQ(find_in_path("sh", "/nonexistent_vibwalk:/bin"), "/bin/sh");
  EXPECT_EQ(find_in_path("sh", "::/bin"), "/bin/sh");  // empty entries are skipped
  EXPECT_EQ(find_in_path("sh", ""), "");
  EXPECT_EQ(find_in_path("no_such_program_vibwalk", "/bin:/usr/bin"), "");
  EXPECT_EQ(find_in_path("passwd", "/etc"), "");  // a regular file, but not executable
}
