#pragma once
// Labels on pictures (colour-bar ranges, view names): a 5x7 pixel font for digits, letters
// (lower case drawn as upper case, except 'e' for exponents) and . - + = : / ( ) , and space.
#include <string_view>

#include "render/image.hpp"

namespace meshspline::render {

// Width in pixels of text drawn at the given integer scale (one column of spacing per glyph).
int text_width(std::string_view text, int scale = 1);
inline constexpr int kGlyphHeight = 7;

// Draws text with its top-left corner at (x, y); pixels outside the image are skipped.
// Throws std::invalid_argument for a character the font lacks.
void draw_text(Image& image, int x, int y, std::string_view text, Rgb colour, int scale = 1);

}  // namespace meshspline::render
