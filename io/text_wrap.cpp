#include "io/text_wrap.hpp"

#include <algorithm>

namespace vac::io {
namespace {

bool continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// The byte offset after `columns` display columns of s from `from`.
std::size_t advance(const std::string& s, std::size_t from, std::size_t columns) {
  std::size_t i = from, seen = 0;
  while (i < s.size()) {
    if (!continuation(s[i])) {
      if (seen == columns) break;
      ++seen;
    }
    ++i;
  }
  return i;
}

}  // namespace

std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return !continuation(c); }));
}

std::vector<std::string> wrap(const std::string& text, std::size_t width, const std::string& indent,
                              std::size_t max_lines) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size() && lines.size() < max_lines) {
    const std::string prefix = lines.empty() ? "" : indent;
    const std::size_t room = width > display_width(prefix) ? width - display_width(prefix) : 1;
    std::size_t end = advance(text, pos, room);
    if (end < text.size()) {
      const std::size_t space = text.rfind(' ', end);
      if (space != std::string::npos && space > pos) end = space;
    }
    lines.push_back(prefix + text.substr(pos, end - pos));
    pos = end;
    while (pos < text.size() && text[pos] == ' ') ++pos;
  }
  if (pos < text.size() && !lines.empty()) {
    std::string& last = lines.back();
    while (display_width(last) + 3 > width && !last.empty()) {
      last.pop_back();
      while (!last.empty() && continuation(last.back())) last.pop_back();
    }
    last += "...";
  }
  return lines;
}

std::string wrapped(const std::string& text, std::size_t width, const std::string& indent, std::size_t max_lines) {
  std::string out;
  for (const std::string& l : wrap(text, width, indent, max_lines)) out += l + '\n';
  return out;
}

}  // namespace vac::io
