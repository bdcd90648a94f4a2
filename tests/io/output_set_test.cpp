// OutputSet: the outputs of a run appear all together on commit() or not at all.
#include <jetridge/io.hpp>

#include <gtest/gtest.h>

#include <filesystem>

#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;

bool no_temporaries(const TempDir& dir) {
  for (const auto& name : dir.entries())
    if (name.find(".tmp-") != std::string::npos) return false;
  return true;
}

TEST(output_set, AllOrNothing) {
  TempDir dir;
  const std::string a = dir.write("a.txt", "old a"), b = dir.path("b.txt"), c = dir.path("c.txt");
  try {
    OutputSet outputs;
    write_file_atomic(a, "new a");
    write_file_atomic(b, "new b");
    EXPECT_EQ(testing::read_file(a), "old a");  // nothing in place before commit
    EXPECT_FALSE(std::filesystem::exists(b));
    throw std::runtime_error("the third output failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(testing::read_file(a), "old a");
  EXPECT_FALSE(std::filesystem::exists(b));
  EXPECT_TRUE(no_temporaries(dir));
  {
    OutputSet outputs;
    write_file_atomic(a, "new a");
    write_file_atomic(b, "new b");
    {
      OutputSet inner;  // joins the outer set
      write_file_atomic(c, "new c");
      inner.commit();
    }
    EXPECT_FALSE(std::filesystem::exists(c));
    outputs.commit();
  }
  EXPECT_EQ(testing::read_file(a), "new a");
  EXPECT_EQ(testing::read_file(b), "new b");
  EXPECT_EQ(testing::read_file(c), "new c");
  EXPECT_TRUE(no_temporaries(dir));
  // Without a set each file is committed at once, as before.
  write_file_atomic(b, "once");
  EXPECT_EQ(testing::read_file(b), "once");
}

}  // namespace
}  // namespace jetridge
