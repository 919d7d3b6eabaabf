#pragma once
// A table as printed in a source: one row per quantity, one column per case. CSV with '#' comments;
// header "quantity,unit,<case 1>,<case 2>,...".
#include <filesystem>
#include <string>
#include <vector>

#include "verify/printed_value.hpp"

namespace vac::verify {

struct PrintedTable {
  std::vector<std::string> column_labels;  // the case of each value column, e.g. R_s = "5"
  struct Row {
    std::string quantity, unit;
    std::vector<PrintedValue> cells;
    int line = 0;
  };
  std::vector<Row> rows;
};

// Throws InputError naming the file and line of anything malformed.
PrintedTable read_printed_table(const std::filesystem::path& file);

}  // namespace vac::verify
