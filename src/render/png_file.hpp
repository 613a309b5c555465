#pragma once
// PNG encoding through libpng with fixed settings (compression level, filters, no time or
// text chunks), so that the same image always gives the same bytes.
#include <iosfwd>

#include "render/image.hpp"

namespace meshspline::render {

void write_png(std::ostream& out, const Image& image);

}  // namespace meshspline::render
