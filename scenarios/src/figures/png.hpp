// The SVG figures as PNG images (librsvg and cairo, png.cpp).
#pragma once

#include <string>

namespace dexcube::scenarios::figures {

// The PNG bytes of an SVG document at its own size in pixels, on white.
// Throws std::runtime_error naming --png when librsvg cannot read or draw it.
std::string svg_to_png(const std::string& svg);

}  // namespace dexcube::scenarios::figures
