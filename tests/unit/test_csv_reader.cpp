// readCsvTable: the one reader of slidebeam's CSV files (sensors.csv, study tables).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/errors.h"
#include "output/csv_reader.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

class CsvFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string p = test::tempDir("sb-csv") + "/t.csv";
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
};

TEST_F(CsvFile, NumbersEmptyCellsAndTextCells) {
  const CsvTable t = readCsvTable(write("t,a.x,status\n0,1.5,completed\n0.1,,\"failed, at t = 1\"\n"));
  ASSERT_EQ(t.header, (std::vector<std::string>{"t", "a.x", "status"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], 1.5);
  EXPECT_TRUE(std::isnan(t.rows[0][2]));
  EXPECT_TRUE(std::isnan(t.rows[1][1]));
  EXPECT_TRUE(std::isnan(t.rows[1][2]));  // a quoted cell with a comma is one cell
  EXPECT_FALSE(t.torn);
  EXPECT_EQ(t.column("a.x"), 1);
  EXPECT_EQ(t.column("b"), -1);
}

TEST_F(CsvFile, ALastLineWithoutItsLineEndIsTornAndLeftOut) {
  const CsvTable t = readCsvTable(write("t,a\n0,1\n0.1,2\n0.2,3"));
  EXPECT_TRUE(t.torn);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][1], 2);
}

TEST_F(CsvFile, CrlfLineEndsAndShortLines) {
  const CsvTable t = readCsvTable(write("t,a,b\r\n0,1\r\n"));
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][1], 1);
  EXPECT_TRUE(std::isnan(t.rows[0][2]));
}

TEST_F(CsvFile, ALineLongerThanTheHeaderIsAnErrorNamingTheLine) {
  const std::string p = write("t,a\n0,1\n0.1,2,3\n");
  try {
    readCsvTable(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p + ":3: 3 cells, the header has 2"), std::string::npos) << e.what();
  }
}

TEST_F(CsvFile, MissingOrEmptyFilesAreErrors) {
  EXPECT_THROW(readCsvTable(write("")), InputError);
  EXPECT_THROW(readCsvTable("/nonexistent/sensors.csv"), InputError);
}

}  // namespace
}  // namespace slidebeam
