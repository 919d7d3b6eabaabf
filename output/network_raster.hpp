#pragma once
// A contact network too large to draw as vectors (a 1e6-disk network is 134 MB of SVG), drawn as pixels:
// each contact a one-pixel line in its force's colour (where lines share a pixel, the largest force's),
// each skin outline in black, then encoded as PNG (libpng) for an <image> in the SVG, whose legend stays
// in vectors. Particles themselves are below a pixel at such sizes and are not drawn.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/vec2.hpp"

namespace vac::output {

struct RasterLine {
  Vec2 from, to;  // px
  double level;   // the colour scale's 0..1 (larger wins a shared pixel); negative: black (an outline)
};

// The PNG of `lines` on a white width x height image, as a data: URI; `colour_at` maps a level to an
// "#rrggbb" colour.
std::string network_png_data_uri(int width, int height, const std::vector<RasterLine>& lines,
                                 const std::function<std::string(double)>& colour_at);

}  // namespace vac::output
