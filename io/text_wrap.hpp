#pragma once
// Terminal text that fits: the toolkit's terminal output keeps to 100 columns (display columns: a UTF-8
// character counts once). Long messages are wrapped at spaces, continuation lines indented.
#include <cstddef>
#include <string>
#include <vector>

namespace vac::io {

inline constexpr std::size_t terminal_width = 100;

std::size_t display_width(const std::string& s);
// `text` broken into lines of at most `width` columns at spaces (a word longer than a line is cut),
// every line after the first prefixed by `indent`. At most `max_lines` lines; a cut last line ends in "...".
std::vector<std::string> wrap(const std::string& text, std::size_t width = terminal_width,
                              const std::string& indent = "    ", std::size_t max_lines = 1000);
std::string wrapped(const std::string& text, std::size_t width = terminal_width, const std::string& indent = "    ",
                    std::size_t max_lines = 1000);  // the lines joined, each ending in '\n'

}  // namespace vac::io
