// @brief InputFile (block reads with read_file's checks) and read_file built on it: the same
// refusals and messages either way.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/read_file.hpp"

using namespace wifixr;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  const auto d = fs::temp_directory_path() / ("wifixr_read_file_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(InputFile, ReadsInBlocksToTheEnd) {
  const auto p = scratch() / "text.txt";
  std::ofstream(p) << "0123456789abcdef";
  auto f = InputFile::open(p, "test file");
  ASSERT_TRUE(f.ok()) << f.error().message();
  EXPECT_EQ(f->size(), 16u);
  std::string got;
  char buf[5];
  for (;;) {
    auto n = f->read(buf, sizeof buf);
    ASSERT_TRUE(n.ok());
    if (*n == 0) break;
    EXPECT_LE(*n, sizeof buf);
    got.append(buf, *n);
  }
  EXPECT_EQ(got, "0123456789abcdef");
  EXPECT_EQ(read_file(p).value(), got);
}

TEST(InputFile, RefusesWhatReadFileRefusesWithTheSameMessages) {
  const auto dir = scratch();
  const auto big = dir / "big.txt";
  std::ofstream(big) << std::string(2048, 'x');
  for (const fs::path& p : {dir / "missing.txt", dir, big, fs::path("/dev/zero"), fs::path()}) {
    auto f = InputFile::open(p, "test file", 1024);
    auto r = read_file(p, "test file", 1024);
    ASSERT_FALSE(f.ok()) << p;
    ASSERT_FALSE(r.ok()) << p;
    EXPECT_EQ(f.error().message(), r.error().message());
    EXPECT_EQ(f.error().kind, r.error().kind);
  }
  EXPECT_EQ(InputFile::open(dir / "missing.txt", "test file").error().message(),
            (dir / "missing.txt").string() + ": test file does not exist");
  EXPECT_EQ(InputFile::open(big, "test file", 1024).error().kind, ErrorKind::kTooLarge);
  EXPECT_NE(InputFile::open(dir, "test file").error().message().find("not a regular file (a directory)"),
            std::string::npos);
}

TEST(InputFile, AFileThatGrowsPastTheLimitWhileReadIsRefused) {
  const auto p = scratch() / "grows.txt";
  std::ofstream(p) << std::string(1000, 'a');
  auto f = InputFile::open(p, "test file", 1024);
  ASSERT_TRUE(f.ok());
  std::ofstream(p, std::ios::app) << std::string(1000, 'b');
  char buf[4096];
  auto n = f->read(buf, sizeof buf);
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.error().kind, ErrorKind::kTooLarge);
  EXPECT_NE(n.error().message().find("test file larger than 0 MiB (1024 bytes)"), std::string::npos)
      << n.error().message();
}
