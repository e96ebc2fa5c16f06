// @brief read_csv_with_header: the header record, the reader at the first data row, and the
// errors of an empty, missing or unreadable file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "assets/csv/csv_reader.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;

namespace {

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("wifixr_csv_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

}  // namespace

TEST(CsvWithHeader, HeaderThenTheFirstDataRow) {
  const fs::path p = write_temp("rows.csv", "\xEF\xBB\xBF\nlat,\"lon\nE\",h\n1,2,3\n");
  auto csv = read_csv_with_header(p, "test CSV", 1 << 20);
  ASSERT_TRUE(csv.ok()) << csv.error().message();
  EXPECT_EQ(csv->header.line, 2u);
  ASSERT_EQ(csv->header.fields.size(), 3u);
  EXPECT_EQ(csv->header.fields[1], "lon\nE");
  CsvRecord row;
  auto got = csv->reader.next(row);
  ASSERT_TRUE(got.ok());
  ASSERT_TRUE(got.value());
  EXPECT_EQ(row.line, 4u);
  EXPECT_EQ(row.fields, (std::vector<std::string>{"1", "2", "3"}));
  fs::remove(p);
}

TEST(CsvWithHeader, EmptyFileSaysSo) {
  const fs::path p = write_temp("empty.csv", "\n\n");
  auto csv = read_csv_with_header(p, "test CSV", 1 << 20);
  ASSERT_FALSE(csv.ok());
  EXPECT_EQ(csv.error().message(), p.string() + ": file is empty (expected a header line)");
  fs::remove(p);
}

TEST(CsvWithHeader, ReaderErrorsPassThrough) {
  const fs::path big = write_temp("big.csv", std::string(100, 'x') + "\n");
  auto too_big = read_csv_with_header(big, "test CSV", 10);
  ASSERT_FALSE(too_big.ok());
  EXPECT_EQ(too_big.error().kind, wifixr::ErrorKind::kTooLarge) << too_big.error().message();
  fs::remove(big);

  const fs::path open = write_temp("open.csv", "a,\"b\n");
  auto unclosed = read_csv_with_header(open, "test CSV", 1 << 20);
  ASSERT_FALSE(unclosed.ok());
  EXPECT_EQ(unclosed.error().message(), open.string() + ":1: quoted field is never closed");
  fs::remove(open);

  const fs::path none = fs::temp_directory_path() / "wifixr_no_such.csv";
  auto missing = read_csv_with_header(none, "test CSV", 1 << 20);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message(), none.string() + ": test CSV does not exist");
}
