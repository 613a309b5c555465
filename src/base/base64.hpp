#pragma once
// RFC 4648 base64 of bytes, for data: URIs and the data of HTML pages.
#include <string>
#include <string_view>

namespace meshspline::base {

std::string base64(std::string_view bytes);

}  // namespace meshspline::base
