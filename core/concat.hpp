#pragma once
// Joins message parts through a stream. GCC 12 at -O2 reports false -Wrestrict overlaps on chains of
// `"literal" + std::string` that begin with a literal (PR 105329); a stream sidesteps them. For text
// parts: numbers go through format_number or significant first.
#include <sstream>
#include <string>

namespace vac {

template <class... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

}  // namespace vac
