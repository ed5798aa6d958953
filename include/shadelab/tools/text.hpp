// shadelab/tools/text.hpp — labels in a real font: DejaVu Sans through FreeType.
//
// Owns: loading the font (once per process), laying out a UTF-8 string (advances and kerning) and
// blending its anti-aliased glyphs into an Image. Where the font file is absent (Debian's
// fonts-dejavu-core not installed) the text is drawn with the built-in bitmap font instead, at the
// nearest whole scale, so that a picture never goes unlabelled. Must not touch: what the image holds
// (plots, sheets) beyond the pixels the glyphs cover.
#pragma once

#include <string>

#include "shadelab/image/image.hpp"

namespace shadelab {

// Where the font is read from: $SHADELAB_FONT when set, else Debian's DejaVu Sans.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
std::string font_path();
// True when the font file loaded (text is FreeType's); false when the bitmap fallback draws it.
bool real_font_available();

// Draws `utf8` with the top of its line box at y and its pen starting at x, glyphs `pixel_size` pixels
// high (the em), blended into the image by their coverage: out = in + coverage·(colour − in).
void draw_text(Image& image, int x, int y, const std::string& utf8, int pixel_size, Vec3 colour);
// The advance width of `utf8` at `pixel_size` (the pixels draw_text moves the pen by).
int text_width(const std::string& utf8, int pixel_size);
// The height of the line box (ascender − descender) at `pixel_size`.
int text_height(int pixel_size);
// `utf8`, or as much of it as fits `width` pixels followed by "…".
std::string fit_text(const std::string& utf8, int pixel_size, int width);

}  // namespace shadelab
