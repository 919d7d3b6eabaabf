#include "io/csv_reader.hpp"

#include <cstdlib>
#include <fstream>

#include "core/input_error.hpp"

namespace vac::io {
namespace {

std::string trimmed(const std::string& s, std::size_t begin, std::size_t end) {
  while (begin < end && (s[begin] == ' ' || s[begin] == '\t' || s[begin] == '\r')) ++begin;
  while (end > begin && (s[end - 1] == ' ' || s[end - 1] == '\t' || s[end - 1] == '\r')) --end;
  return s.substr(begin, end - begin);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(line, start, comma == std::string::npos ? line.size() : comma));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

CsvTable read_csv(std::istream& in, const std::string& source) {
  CsvTable table;
  table.source = source;
  std::string line;
  int number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    const std::string content = trimmed(line, 0, line.size());
    if (content.empty() || content[0] == '#') continue;
    CsvRow row{number, split(line)};
    if (!have_header) {
      table.header = std::move(row);
      have_header = true;
    } else {
      table.rows.push_back(std::move(row));
    }
  }
  if (!have_header) throw InputError(source + ": empty file, no header line");
  return table;
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) throw MissingFileError(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open for reading");
  return read_csv(in, file.string());
}

double csv_number(const CsvTable& table, const CsvRow& row, std::size_t index, const std::string& name) {
  const std::string& text = row.fields.at(index);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw InputError(table.where(row) + name + " = '" + text + "' is not a number");
  return v;
}

}  // namespace vac::io
