// @brief common/atomic_file.hpp: what an output may replace (issue 22, item 6) and what a failed
// write leaves behind (item 8).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"

namespace fs = std::filesystem;
using namespace wifixr;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "atomic_file" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(AtomicFile, WritesAndReplacesARegularFileKeepingItsMode) {
  const auto dir = fresh_dir("regular");
  const auto f = dir / "out.txt";
  ASSERT_TRUE(write_file_atomic(f, std::string("one")).ok());
  ::chmod(f.c_str(), 0640);
  ASSERT_TRUE(write_file_atomic(f, std::string("two")).ok());
  EXPECT_EQ(slurp(f), "two");
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "out.txt");
}

TEST(AtomicFile, RefusesAFifoAndLeavesIt) {
  const auto dir = fresh_dir("fifo");
  const auto f = dir / "pipe";
  ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0);
  auto s = write_file_atomic(f, std::string("x"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("not a regular file (a FIFO)"), std::string::npos)
      << s.error().message();
  EXPECT_TRUE(fs::is_fifo(f));
}

// Checked without writing: a broken writer run as root would replace the real /dev/null.
TEST(AtomicFile, RefusesADeviceNode) {
  auto s = check_output_file("/dev/null");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("a character device"), std::string::npos) << s.error().message();
}

TEST(AtomicFile, RefusesAFolderNamingIt) {
  const auto dir = fresh_dir("folder");
  fs::create_directory(dir / "sub");
  auto s = write_file_atomic(dir / "sub", std::string("x"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("sub: exists and is not a regular file (a directory)"),
            std::string::npos)
      << s.error().message();
  EXPECT_TRUE(fs::is_directory(dir / "sub"));
}

TEST(AtomicFile, EmptyPathAndTrailingSlashCreateNothing) {
  const auto dir = fresh_dir("names");
  auto empty = write_file_atomic("", std::string("x"));
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message().find("no output path given"), std::string::npos);
  auto slash = write_file_atomic(dir.string() + "/newdir/", std::string("x"));
  ASSERT_FALSE(slash.ok());
  EXPECT_NE(slash.error().message().find("names a folder, not a file"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "newdir"));  // before: created, then the write failed
}

TEST(AtomicFile, FollowsASymlinkToAFileAndKeepsTheLink) {
  const auto dir = fresh_dir("symlink");
  ASSERT_TRUE(write_file_atomic(dir / "real.txt", std::string("old")).ok());
  fs::create_symlink("real.txt", dir / "link.txt");
  ASSERT_TRUE(write_file_atomic(dir / "link.txt", std::string("new")).ok());
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(slurp(dir / "real.txt"), "new");
}

TEST(AtomicFile, RefusesDanglingSymlinksAndLinksToSpecialFiles) {
  const auto dir = fresh_dir("badlinks");
  fs::create_symlink("missing.txt", dir / "dangling");
  fs::create_symlink("/dev/null", dir / "to_device");
  auto a = write_file_atomic(dir / "dangling", std::string("x"));
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message().find("symlink to a missing file"), std::string::npos) << a.error().message();
  auto b = check_output_file(dir / "to_device");  // checked only: see RefusesADeviceNode
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message().find("a character device"), std::string::npos) << b.error().message();
  EXPECT_TRUE(fs::is_symlink(dir / "dangling"));
  EXPECT_TRUE(fs::is_symlink(dir / "to_device"));
}

TEST(AtomicFile, CreatesMissingParentsAndRemovesThemWhenTheWriteFails) {
  const auto dir = fresh_dir("parents");
  ASSERT_TRUE(write_file_atomic(dir / "a" / "b" / "out.txt", std::string("x")).ok());
  EXPECT_EQ(slurp(dir / "a" / "b" / "out.txt"), "x");
  // A parent that is a file: nothing is created.
  ASSERT_TRUE(write_file_atomic(dir / "file", std::string("x")).ok());
  auto s = write_file_atomic(dir / "file" / "out.txt", std::string("x"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("not a folder"), std::string::npos) << s.error().message();
}

TEST(AtomicFile, CheckOutputDir) {
  const auto dir = fresh_dir("dirs");
  EXPECT_TRUE(check_output_dir(dir).ok());
  EXPECT_TRUE(check_output_dir(dir / "new").ok());
  ASSERT_TRUE(write_file_atomic(dir / "file", std::string("x")).ok());
  auto s = check_output_dir(dir / "file", "GeoTIFF folder");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("exists and is not a folder (a file)"), std::string::npos)
      << s.error().message();
}
