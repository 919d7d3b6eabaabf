#include "verify/printed_table.hpp"

#include "core/input_error.hpp"
#include "io/csv_reader.hpp"

namespace vac::verify {

PrintedTable read_printed_table(const std::filesystem::path& file) {
  const io::CsvTable csv = io::read_csv(file);
  const auto& header = csv.header.fields;
  if (header.size() < 3 || header[0] != "quantity" || header[1] != "unit")
    throw InputError(csv.where(csv.header) + "the header must be quantity,unit,<case>,...");
  PrintedTable table;
  table.column_labels.assign(header.begin() + 2, header.end());
  for (const io::CsvRow& r : csv.rows) {
    if (r.fields.size() != header.size())
      throw InputError(csv.where(r) + "expected " + std::to_string(header.size()) + " fields, found " +
                       std::to_string(r.fields.size()));
    PrintedTable::Row row{r.fields[0], r.fields[1], {}, r.line};
    for (std::size_t c = 2; c < r.fields.size(); ++c) {
      try {
        row.cells.push_back(parse_printed_value(r.fields[c]));
      } catch (const std::invalid_argument& e) {
        throw InputError(csv.where(r) + "column " + table.column_labels[c - 2] + ": " + e.what());
      }
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace vac::verify
