#pragma once
// Labels on pictures (colour-bar ranges, view names): a 5x7 pixel font for digits, letters
// (lower case drawn as upper case, except 'e' for exponents) and . - + = : / ( ) , and space.
#include <string_view>

#include "render/image.hpp"

namespace meshspline::render {

inline constexpr int kGlyphHeight = 7;

// Draws text with its top-left corner at (x, y); pixels outside the image are skipped.
// Throws std::invalid_argument for a character the font lacks.
void draw_text(Image& image, int x, int y, std::string_view text, Rgb colour, int scale = 1);

}  // namespace meshspline::render
