// tools/text.cpp — owns the font: DejaVu Sans through FreeType, with the bitmap font as fallback.
#include "shadelab/tools/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <stb_easy_font.h>

namespace shadelab {
namespace {

// The font, loaded on first use and kept for the process: reading and parsing the file for every label
// of a sheet would cost more than drawing them. FreeType faces are not thread-safe, so every use holds
// the lock.
struct Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::mutex lock;

  Font() {
    if (FT_Init_FreeType(&library) != 0) {
      library = nullptr;
      return;
    }
    if (FT_New_Face(library, font_path().c_str(), 0, &face) != 0) face = nullptr;
  }
  ~Font() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;
};

Font& font() {
  static Font instance;
  return instance;
}

// UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int extra = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size() + (extra == 0 ? 1 : 0)) {  // a sequence cut short
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? b : b & (0x3F >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto c = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((c >> 6) != 2) ok = false;
      cp = (cp << 6) | (c & 0x3F);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

// The bitmap fallback (stb_easy_font): its glyphs are about 7 units tall in a 12-unit line.
int bitmap_scale(int pixel_size) { return std::max(1, static_cast<int>(std::lround(pixel_size / 10.0))); }

void draw_bitmap_text(Image& image, int x, int y, const std::string& text, int pixel_size, Vec3 colour) {
  const int scale = bitmap_scale(pixel_size);
  std::vector<float> buffer(16 * 2048);  // stb_easy_font emits quads of 4 vertices × 4 floats
  std::string ascii = text;
  for (char& c : ascii)
    if (static_cast<unsigned char>(c) >= 0x80) c = '?';
  const int quads = stb_easy_font_print(0.0f, 0.0f, ascii.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size() * sizeof(float)));
  const int top = y + (text_height(pixel_size) - 7 * scale) / 2;
  for (int q = 0; q < quads; ++q) {
    const float* v = buffer.data() + 16 * q;
    const int x0 = x + static_cast<int>(v[0]) * scale, y0 = top + static_cast<int>(v[1]) * scale;
    const int x1 = x + static_cast<int>(v[8]) * scale, y1 = top + static_cast<int>(v[9]) * scale;
    for (int py = std::max(0, y0); py < std::min(image.height, y1); ++py)
      for (int px = std::max(0, x0); px < std::min(image.width, x1); ++px) image.at(px, py) = colour;
  }
}

int bitmap_text_width(const std::string& text, int pixel_size) {
  std::string ascii = text;
  return stb_easy_font_width(ascii.data()) * bitmap_scale(pixel_size);
}

// Walks the glyphs of `text` at `pixel_size` with the lock held, calling visit(glyph slot, pen x) for each;
// returns the final pen position (the advance width).
template <class Visit>
int layout(Font& f, const std::string& text, int pixel_size, Visit&& visit) {
  FT_Set_Pixel_Sizes(f.face, 0, static_cast<FT_UInt>(pixel_size));
  const bool kerning = FT_HAS_KERNING(f.face);
  FT_UInt previous = 0;
  long pen = 0;  // 26.6 fixed point
  for (char32_t cp : decode_utf8(text)) {
    const FT_UInt glyph = FT_Get_Char_Index(f.face, cp);
    if (kerning && previous && glyph) {
      FT_Vector delta;
      if (FT_Get_Kerning(f.face, previous, glyph, FT_KERNING_DEFAULT, &delta) == 0) pen += delta.x;
    }
    if (FT_Load_Glyph(f.face, glyph, FT_LOAD_DEFAULT) != 0) continue;
    visit(f.face->glyph, static_cast<int>((pen + 32) >> 6));
    pen += f.face->glyph->advance.x;
    previous = glyph;
  }
  return static_cast<int>((pen + 32) >> 6);
}

}  // namespace

std::string font_path() {
  const char* chosen = std::getenv("SHADELAB_FONT");
  return chosen && *chosen ? chosen : kDefaultFontPath;
}

bool real_font_available() { return font().face != nullptr; }

int text_height(int pixel_size) {
  if (pixel_size < 1) return 0;
  Font& f = font();
  if (!f.face) return (12 * bitmap_scale(pixel_size) + pixel_size) / 2;
  std::lock_guard<std::mutex> hold(f.lock);
  FT_Set_Pixel_Sizes(f.face, 0, static_cast<FT_UInt>(pixel_size));
  return static_cast<int>((f.face->size->metrics.ascender - f.face->size->metrics.descender + 63) >> 6);
}

int text_width(const std::string& utf8, int pixel_size) {
  if (pixel_size < 1) return 0;
  Font& f = font();
  if (!f.face) return bitmap_text_width(utf8, pixel_size);
  std::lock_guard<std::mutex> hold(f.lock);
  return layout(f, utf8, pixel_size, [](FT_GlyphSlot, int) {});
}

void draw_text(Image& image, int x, int y, const std::string& utf8, int pixel_size, Vec3 colour) {
  if (pixel_size < 1 || utf8.empty()) return;
  Font& f = font();
  if (!f.face) return draw_bitmap_text(image, x, y, utf8, pixel_size, colour);
  std::lock_guard<std::mutex> hold(f.lock);
  FT_Set_Pixel_Sizes(f.face, 0, static_cast<FT_UInt>(pixel_size));
  const int baseline = y + static_cast<int>((f.face->size->metrics.ascender + 63) >> 6);
  layout(f, utf8, pixel_size, [&](FT_GlyphSlot slot, int pen) {
    if (FT_Render_Glyph(slot, FT_RENDER_MODE_NORMAL) != 0) return;
    const FT_Bitmap& bitmap = slot->bitmap;
    const int left = x + pen + slot->bitmap_left, top = baseline - slot->bitmap_top;
    for (unsigned row = 0; row < bitmap.rows; ++row) {
      const int py = top + static_cast<int>(row);
      if (py < 0 || py >= image.height) continue;
      const unsigned char* line = bitmap.buffer + static_cast<std::ptrdiff_t>(row) * bitmap.pitch;
      for (unsigned column = 0; column < bitmap.width; ++column) {
        const int px = left + static_cast<int>(column);
        if (px < 0 || px >= image.width || line[column] == 0) continue;
        const float coverage = static_cast<float>(line[column]) / 255.0f;
        Vec3& p = image.at(px, py);
        p += coverage * (colour - p);
      }
    }
  });
}

std::string fit_text(const std::string& utf8, int pixel_size, int width) {
  if (text_width(utf8, pixel_size) <= width) return utf8;
  const std::string ellipsis = real_font_available() ? "\u2026" : "...";
  std::string shortened = utf8;
  while (!shortened.empty()) {
    // Drop one whole code point (continuation bytes first).
    std::size_t cut = shortened.size() - 1;
    while (cut > 0 && (static_cast<unsigned char>(shortened[cut]) >> 6) == 2) --cut;
    shortened.erase(cut);
    if (text_width(shortened + ellipsis, pixel_size) <= width) break;
  }
  return shortened + ellipsis;
}

}  // namespace shadelab
