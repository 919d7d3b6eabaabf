#include "output/network_raster.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vac::output {
namespace {

// Base64 of the PNG bytes, for a data: URI.
std::string base64(const std::vector<unsigned char>& bytes) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((bytes.size() + 2) / 3));
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned v = (unsigned{bytes[i]} << 16) | (i + 1 < bytes.size() ? unsigned{bytes[i + 1]} << 8 : 0u) |
                       (i + 2 < bytes.size() ? unsigned{bytes[i + 2]} : 0u);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

}  // namespace

std::string network_png_data_uri(int width, int height, const std::vector<RasterLine>& lines,
                                 const std::function<std::string(double)>& colour_at) {
  // Per pixel the largest level drawn there (-2: nothing, -1: black), coloured at the end.
  std::vector<float> level(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), -2.0f);
  auto plot = [&](long x, long y, float v) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    float& p = level[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
    if (v < 0 ? p < 0 : v > p) p = v < 0 ? -1.0f : v;  // outlines over nothing, forces over weaker forces
  };
  for (const RasterLine& l : lines) {
    // A DDA over the longer axis: one pixel a step, at most width + height steps.
    const double dx = l.to.x - l.from.x, dy = l.to.y - l.from.y;
    const double length = std::max(std::fabs(dx), std::fabs(dy));
    if (!std::isfinite(length)) continue;
    const long steps = std::min<long>(static_cast<long>(std::ceil(length)), width + height);
    const float v = static_cast<float>(l.level);
    for (long k = 0; k <= steps; ++k) {
      const double t = steps > 0 ? static_cast<double>(k) / static_cast<double>(steps) : 0.0;
      plot(std::lround(l.from.x + t * dx), std::lround(l.from.y + t * dy), v);
    }
  }
  std::vector<unsigned char> rgb(level.size() * 3, 255);
  for (std::size_t i = 0; i < level.size(); ++i) {
    if (level[i] == -2.0f) continue;
    if (level[i] < 0) {
      rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = 0;
      continue;
    }
    const std::string c = colour_at(level[i]);  // "#rrggbb"
    for (int k = 0; k < 3; ++k)
      rgb[3 * i + static_cast<std::size_t>(k)] =
          static_cast<unsigned char>(std::stoi(c.substr(1 + 2 * static_cast<std::size_t>(k), 2), nullptr, 16));
  }
  std::vector<unsigned char> bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: cannot start a PNG");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: the network's PNG could not be encoded");
  }
  png_set_write_fn(png, &bytes, append_bytes, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width) * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return "data:image/png;base64," + base64(bytes);
}

}  // namespace vac::output
