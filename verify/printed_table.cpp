#include "verify/printed_table.hpp"

#include <fstream>
#include <sstream>

#include "verify/scenario.hpp"

namespace vac::verify {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  return fields;
}

}  // namespace

PrintedTable read_printed_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string() + ": cannot open the table");
  PrintedTable table;
  std::string line;
  int number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split_csv_line(line);
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    if (!have_header) {
      if (fields.size() < 3 || fields[0] != "quantity" || fields[1] != "unit")
        throw ScenarioError(where + "the header must be quantity,unit,<case>,...");
      table.column_labels.assign(fields.begin() + 2, fields.end());
      have_header = true;
      continue;
    }
    if (fields.size() != table.column_labels.size() + 2)
      throw ScenarioError(where + "expected " + std::to_string(table.column_labels.size() + 2) + " fields, found " +
                          std::to_string(fields.size()));
    PrintedTable::Row row{fields[0], fields[1], {}, number};
    for (std::size_t c = 2; c < fields.size(); ++c) {
      try {
        row.cells.push_back(parse_printed_value(fields[c]));
      } catch (const std::invalid_argument& e) {
        throw ScenarioError(where + "column " + table.column_labels[c - 2] + ": " + e.what());
      }
    }
    table.rows.push_back(std::move(row));
  }
  if (!have_header) throw ScenarioError(file.string() + ": no header line");
  return table;
}

}  // namespace vac::verify
