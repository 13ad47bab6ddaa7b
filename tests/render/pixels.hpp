#pragma once
// Counting pixels of a colour in rendered frames (render and CLI tests).
#include <cstddef>

#include "raekit/render/image.hpp"

namespace raekit::render::test {

/// Pixels clearly green (a ghost whose part lies right there): G above R and B by 60.
inline std::size_t green_pixels(const Image& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.pixel(x, y);
      if (p[1] > p[0] + 60 && p[1] > p[2] + 60) ++n;
    }
  return n;
}

}  // namespace raekit::render::test
