// The one CSV reader: comments, blank lines, trimming, CRLF, a UTF-8 BOM, and errors naming the line.
#include <gtest/gtest.h>

#include <sstream>

#include "core/input_error.hpp"
#include "io/csv_reader.hpp"

namespace vac::io {
namespace {

TEST(CsvReader, SkipsCommentsAndBlankLinesAndTrimsFields) {
  std::istringstream in("# a comment\n\n x , y ,r\r\n1, 2 ,3\r\n  # indented comment\n4,5,6\n");
  const CsvTable t = read_csv(in, "disks.csv");
  EXPECT_EQ(t.header.fields, (std::vector<std::string>{"x", "y", "r"}));
  EXPECT_EQ(t.header.line, 3);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].fields, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(t.rows[1].line, 6);
  EXPECT_EQ(csv_number(t, t.rows[1], 2, "r"), 6.0);
}

TEST(CsvReader, AcceptsAByteOrderMark) {
  std::istringstream in("\xEF\xBB\xBFx,y,r\n0,0,1\n");
  EXPECT_EQ(read_csv(in, "bom.csv").header.fields, (std::vector<std::string>{"x", "y", "r"}));
}

TEST(CsvReader, ErrorsNameTheSourceAndTheLine) {
  std::istringstream in("x,y,r\n1,two,3\n");
  const CsvTable t = read_csv(in, "disks.csv");
  try {
    csv_number(t, t.rows[0], 1, "y");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "disks.csv:2: y = 'two' is not a number");
  }
  std::istringstream empty("# nothing\n");
  EXPECT_THROW(read_csv(empty, "empty.csv"), InputError);
}

}  // namespace
}  // namespace vac::io
