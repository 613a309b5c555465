// PNG output decoded again by libpng's own reader, and the same bytes for the same image.
#include <png.h>

#include <sstream>

#include <gtest/gtest.h>

#include "render/png_file.hpp"

namespace meshspline::render {
namespace {

Image test_pattern() {
  Image image(37, 23, {0, 0, 0});
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      image.set(x, y,
                {static_cast<std::uint8_t>(7 * x), static_cast<std::uint8_t>(11 * y),
                 static_cast<std::uint8_t>((x * y) % 256)});
    }
  }
  return image;
}

std::string encoded(const Image& image) {
  std::ostringstream out;
  write_png(out, image);
  return out.str();
}

TEST(PngFile, DecodesToTheSamePixels) {
  const Image image = test_pattern();
  const std::string bytes = encoded(image);
  png_image decoded{};
  decoded.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&decoded, bytes.data(), bytes.size()));
  EXPECT_EQ(decoded.width, 37u);
  EXPECT_EQ(decoded.height, 23u);
  decoded.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(decoded));
  ASSERT_TRUE(png_image_finish_read(&decoded, nullptr, pixels.data(), 0, nullptr));
  EXPECT_EQ(pixels, image.rgb);
}

TEST(PngFile, SameImageSameBytes) {
  EXPECT_EQ(encoded(test_pattern()), encoded(test_pattern()));
}

TEST(PngFile, HasNoTimeOrTextChunk) {
  const std::string bytes = encoded(test_pattern());
  for (const char* chunk : {"tIME", "tEXt", "zTXt", "iTXt"}) {
    EXPECT_EQ(bytes.find(chunk), std::string::npos) << chunk;
  }
}

}  // namespace
}  // namespace meshspline::render
