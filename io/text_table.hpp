#pragma once
// Fixed-width text tables for the terminal: a header row, a unit row, then data rows.
#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "io/text_wrap.hpp"

namespace vac::io {

class TextTable {
public:
  void add_column(std::string header, std::string unit) {
    headers_.push_back(std::move(header));
    units_.push_back(std::move(unit));
  }
  void add_row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }

  void print(std::ostream& out) const {
    std::vector<std::size_t> width(headers_.size());
    for (std::size_t c = 0; c < headers_.size(); ++c) {
      width[c] = std::max(display_width(headers_[c]), display_width(units_[c]));
      for (const auto& r : rows_) width[c] = std::max(width[c], display_width(r[c]));
    }
    auto print_row = [&](const std::vector<std::string>& cells) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        out << std::string(width[c] - display_width(cells[c]) + (c ? 2 : 0), ' ') << cells[c];
      }
      out << '\n';
    };
    print_row(headers_);
    print_row(units_);
    for (const auto& r : rows_) print_row(r);
  }

private:
  std::vector<std::string> headers_, units_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace vac::io
