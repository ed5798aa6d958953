// src/scene/obj_fast_parse.hpp — a parallel reader for the plain kind of .obj file (private to scene/).
//
// Most model files that come to the thumbnail command are one mesh of `v`, `vt`, `vn` and triangle
// `f` lines. Those are read here on every core, into the same structures tinyobjloader fills, so the
// rest of load_obj does not know which reader ran. Anything else (groups, materials, n-gons, vertex
// colours, an index out of range, a number tinyobj would read differently) makes it return false, and
// tinyobjloader reads the file as before: its features and its messages stay the loader's.
#pragma once

#include <cstddef>
#include <string_view>

#include <tiny_obj_loader.h>

namespace shadelab::detail {

// Fills `attrib` (vertices, texcoords, normals; no colours) and one unnamed shape of triangles with
// material -1, as tinyobj::LoadObj would with triangulation on; false (outputs unspecified) when
// the text is not of the plain kind. `threads`: 0 for all cores; the text is cut into pieces of
// at least `min_piece` bytes (smaller in tests, to cross many piece boundaries).
bool parse_plain_obj(std::string_view text, int threads, tinyobj::attrib_t& attrib, tinyobj::shape_t& shape,
                     std::size_t min_piece = 256 * 1024);

}  // namespace shadelab::detail
