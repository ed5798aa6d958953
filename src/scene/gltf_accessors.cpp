// src/scene/gltf_accessors.cpp — reading glTF accessors safely: every offset, stride and count is
// checked against its buffer view and buffer before a byte is read, so a hostile or broken file is an
// InputError naming the accessor, never an out-of-bounds read. Sparse accessors are applied.
#include "scene/gltf_accessors.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"

namespace shadelab::detail {
namespace {

// No real model has more elements than this in one accessor; more is a corrupt count.
constexpr std::size_t kMaxCount = std::size_t{1} << 28;

std::size_t component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// One component as a double; normalized integers map to [0,1] or [-1,1] (glTF 2.0 §3.11).
double read_component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<signed char>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: return 0.0;
  }
}

// The bytes of `count` elements of `element_size` bytes, `stride` apart, from `offset` in a buffer view.
const unsigned char* view_bytes(const GltfContext& c, int view_index, std::size_t offset, std::size_t count,
                                std::size_t element_size, std::size_t stride, const std::string& where) {
  const tinygltf::Model& m = c.model;
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= m.bufferViews.size())
    throw InputError(c.path, where, fmt::format("bufferView {} does not exist (the file has {})", view_index, m.bufferViews.size()));
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(view_index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
    throw InputError(c.path, where, fmt::format("bufferView {} refers to buffer {}, which does not exist", view_index, view.buffer));
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    throw InputError(c.path, where, fmt::format("bufferView {} runs past the end of buffer {} ({} bytes)", view_index,
                                                view.buffer, data.size()));
  if (count == 0) return data.data();
  const std::size_t span = offset + stride * (count - 1) + element_size;  // count <= kMaxCount, stride <= 255+: no overflow
  if (offset > view.byteLength || span > view.byteLength)
    throw InputError(c.path, where, fmt::format("{} elements of {} bytes need {} bytes, but bufferView {} has {}", count,
                                                element_size, span, view_index, view.byteLength));
  return data.data() + view.byteOffset + offset;
}

}  // namespace

AccessorData read_accessor(const GltfContext& c, int index, const std::string& where) {
  const tinygltf::Model& m = c.model;
  if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
    throw InputError(c.path, where, fmt::format("accessor {} does not exist (the file has {})", index, m.accessors.size()));
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
  const std::string at = fmt::format("{} (accessor {})", where, index);
  const std::size_t size = component_size(a.componentType);
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (size == 0 || components <= 0 || components > 16)
    throw InputError(c.path, at, "unknown component type or element type");
  if (a.count > kMaxCount) throw InputError(c.path, at, fmt::format("count {} is absurd", a.count));

  AccessorData out;
  out.components = components;
  out.component_type = a.componentType;
  out.count = a.count;
  out.values.assign(a.count * static_cast<std::size_t>(components), 0.0);  // no bufferView: zeros (§3.6.2.3)
  const std::size_t element = size * static_cast<std::size_t>(components);
  if (a.bufferView >= 0) {
    std::size_t stride = element;
    if (static_cast<std::size_t>(a.bufferView) < m.bufferViews.size()) {
      const std::size_t declared = m.bufferViews[static_cast<std::size_t>(a.bufferView)].byteStride;
      if (declared != 0) {
        if (declared < element || declared > 252 || declared % size != 0)
          throw InputError(c.path, at, fmt::format("byteStride {} does not fit elements of {} bytes", declared, element));
        stride = declared;
      }
    }
    const unsigned char* p = view_bytes(c, a.bufferView, a.byteOffset, a.count, element, stride, at);
    for (std::size_t i = 0; i < a.count; ++i)
      for (int k = 0; k < components; ++k)
        out.values[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(k)] =
            read_component(p + i * stride + static_cast<std::size_t>(k) * size, a.componentType, a.normalized);
  }

  if (a.sparse.isSparse) {
    const auto& s = a.sparse;
    if (s.count < 0 || static_cast<std::size_t>(s.count) > a.count)
      throw InputError(c.path, at, fmt::format("sparse count {} exceeds the accessor's count {}", s.count, a.count));
    const std::size_t n = static_cast<std::size_t>(s.count);
    const std::size_t index_size = component_size(s.indices.componentType);
    if (index_size == 0 || s.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
      throw InputError(c.path, at, "sparse indices must be unsigned integers");
    if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) throw InputError(c.path, at, "negative sparse byteOffset");
    const unsigned char* ip = view_bytes(c, s.indices.bufferView, static_cast<std::size_t>(s.indices.byteOffset), n,
                                         index_size, index_size, at + " sparse indices");
    const unsigned char* vp = view_bytes(c, s.values.bufferView, static_cast<std::size_t>(s.values.byteOffset), n, element,
                                         element, at + " sparse values");
    for (std::size_t i = 0; i < n; ++i) {
      const auto target = static_cast<std::size_t>(read_component(ip + i * index_size, s.indices.componentType, false));
      if (target >= a.count)
        throw InputError(c.path, at, fmt::format("sparse index {} is out of range (count {})", target, a.count));
      for (int k = 0; k < components; ++k)
        out.values[target * static_cast<std::size_t>(components) + static_cast<std::size_t>(k)] =
            read_component(vp + i * element + static_cast<std::size_t>(k) * size, a.componentType, a.normalized);
    }
  }
  return out;
}

std::vector<std::uint32_t> read_indices(const GltfContext& c, int index, std::size_t vertex_count, const std::string& where) {
  const AccessorData data = read_accessor(c, index, where);
  if (data.components != 1 || (data.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                               data.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                               data.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    throw InputError(c.path, where, "indices must be scalar unsigned integers");
  std::vector<std::uint32_t> out(data.count);
  for (std::size_t i = 0; i < data.count; ++i) {
    const double v = data.values[i];
    if (v >= static_cast<double>(vertex_count))
      throw InputError(c.path, where, fmt::format("index {} (element {}) is out of range: the primitive has {} vertices",
                                                  static_cast<std::uint64_t>(v), i, vertex_count));
    out[i] = static_cast<std::uint32_t>(v);
  }
  return out;
}

}  // namespace shadelab::detail
