#include "raekit/render/image.hpp"

#include <png.h>

#include <cassert>
#include <csetjmp>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "raekit/common/atomic_file.hpp"

namespace raekit::render {

std::array<uint8_t, 3> Image::pixel(int x, int y) const {
  assert(x >= 0 && x < width && y >= 0 && y < height);
  const size_t i =
      (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

bool Image::valid() const {
  return width > 0 && height > 0 &&
         rgb.size() == static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
}

namespace {

// libpng reports errors through longjmp: keep the message, jump back, then throw in C++ land.
struct PngError {
  std::string message;
};

void on_error(png_structp png, png_const_charp msg) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  if (err) err->message = msg ? msg : "unknown libpng error";
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), n);
}
void on_flush(png_structp) {}

struct Reader {
  const std::string* bytes;
  size_t pos = 0;
};
void on_read(png_structp png, png_bytep data, png_size_t n) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->pos + n > r->bytes->size()) png_error(png, "truncated PNG data");
  std::memcpy(data, r->bytes->data() + r->pos, n);
  r->pos += n;
}

// RAII for the libpng write/read structs.
struct WriteStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteStruct() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};
struct ReadStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStruct() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

}  // namespace

std::string encode_png(const Image& img) {
  if (!img.valid())
    throw std::invalid_argument(fmt::format("encode_png: invalid image {}x{} with {} bytes",
                                            img.width, img.height, img.rgb.size()));
  std::string out;
  PngError err;
  WriteStruct s;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, on_error, on_warning);
  if (!s.png) throw std::runtime_error("encode_png: png_create_write_struct failed");
  s.info = png_create_info_struct(s.png);
  if (!s.info) throw std::runtime_error("encode_png: png_create_info_struct failed");
  std::vector<png_bytep> rows(static_cast<size_t>(img.height));
  for (int y = 0; y < img.height; ++y)
    rows[static_cast<size_t>(y)] =
        const_cast<png_bytep>(img.rgb.data() + static_cast<size_t>(y) * img.width * 3);
  if (setjmp(png_jmpbuf(s.png))) throw std::runtime_error("encode_png: " + err.message);
  png_set_write_fn(s.png, &out, on_write, on_flush);
  png_set_IHDR(s.png, s.info, static_cast<png_uint_32>(img.width),
               static_cast<png_uint_32>(img.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(s.png, 6);
  png_write_info(s.png, s.info);
  png_write_image(s.png, rows.data());
  png_write_end(s.png, nullptr);
  return out;
}

Image decode_png(const std::string& bytes, const std::string& what) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw std::runtime_error(fmt::format("{}: not a PNG file", what));
  PngError err;
  ReadStruct s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, on_error, on_warning);
  if (!s.png) throw std::runtime_error(what + ": png_create_read_struct failed");
  s.info = png_create_info_struct(s.png);
  if (!s.info) throw std::runtime_error(what + ": png_create_info_struct failed");
  Reader reader{&bytes};
  Image img;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(s.png))) throw std::runtime_error(fmt::format("{}: {}", what, err.message));
  png_set_read_fn(s.png, &reader, on_read);
  png_read_info(s.png, s.info);
  const auto color = png_get_color_type(s.png, s.info);
  const auto depth = png_get_bit_depth(s.png, s.info);
  // Normalise to 8-bit RGB.
  if (depth == 16) png_set_strip_16(s.png);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(s.png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(s.png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA)
    png_set_gray_to_rgb(s.png);
  if (color & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(s.png);
  png_set_interlace_handling(s.png);
  png_read_update_info(s.png, s.info);
  img.width = static_cast<int>(png_get_image_width(s.png, s.info));
  img.height = static_cast<int>(png_get_image_height(s.png, s.info));
  if (png_get_rowbytes(s.png, s.info) != static_cast<size_t>(img.width) * 3)
    png_error(s.png, "unexpected row size after conversion to RGB");
  img.rgb.resize(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 3);
  rows.resize(static_cast<size_t>(img.height));
  for (int y = 0; y < img.height; ++y)
    rows[static_cast<size_t>(y)] = img.rgb.data() + static_cast<size_t>(y) * img.width * 3;
  png_read_image(s.png, rows.data());
  png_read_end(s.png, nullptr);
  return img;
}

void write_png(const std::string& path, const Image& img) {
  raekit::write_file_atomic(path, encode_png(img));
}

Image read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error(fmt::format("{}: read failed", path));
  return decode_png(ss.str(), path);
}

}  // namespace raekit::render
