#pragma once
/// An RGB image in top-down row order, and PNG encoding/decoding with libpng.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace raekit::render {

/// 8-bit RGB pixels, rows top-down (row 0 is the top of the picture), 3 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  ///< width * height * 3 bytes

  /// The pixel at column x, row y (y = 0 is the top). No bounds check beyond an assert.
  [[nodiscard]] std::array<uint8_t, 3> pixel(int x, int y) const;
  /// True when rgb has exactly width * height * 3 bytes and the size is positive.
  [[nodiscard]] bool valid() const;
};

/// Encode `img` as an 8-bit RGB PNG in memory. Throws std::invalid_argument for an invalid image,
/// std::runtime_error if libpng fails.
[[nodiscard]] std::string encode_png(const Image& img);
/// Decode a PNG held in memory (any bit depth/colour type is converted to 8-bit RGB).
/// Throws std::runtime_error naming `what` (e.g. the file name) on malformed data.
[[nodiscard]] Image decode_png(const std::string& bytes, const std::string& what = "png");
/// Write `img` to `path` as PNG atomically (temporary in the same directory, then rename):
/// readers never see a half-written file. Throws std::runtime_error on I/O failure.
void write_png(const std::string& path, const Image& img);
/// Read a PNG file. Throws std::runtime_error naming the path if it cannot be read or decoded.
[[nodiscard]] Image read_png(const std::string& path);

}  // namespace raekit::render
