#pragma once
// The toolkit's one CSV reader: comma-separated fields, each trimmed of blanks; blank lines and lines
// starting with '#' are skipped; a UTF-8 byte-order mark (common in files saved by spreadsheets) and
// CRLF line ends are accepted. The first remaining line is the header. No quoting: none of our formats
// has a comma inside a field.
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace vac::io {

struct CsvRow {
  int line = 0;  // 1-based line number in the source
  std::vector<std::string> fields;
};

struct CsvTable {
  std::string source;  // the file name, for messages
  CsvRow header;
  std::vector<CsvRow> rows;
  std::string where(const CsvRow& row) const { return source + ":" + std::to_string(row.line) + ": "; }
};

// Throws InputError naming the source when it has no header line.
CsvTable read_csv(std::istream& in, const std::string& source);
CsvTable read_csv(const std::filesystem::path& file);  // InputError when it cannot be opened

// Field `index` of `row` as a number; InputError "<source>:<line>: <name> = '<text>' is not a number".
double csv_number(const CsvTable& table, const CsvRow& row, std::size_t index, const std::string& name);

}  // namespace vac::io
