#include "scene/gltf_accessor.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include <tiny_gltf.h>

#include "core/error.hpp"

namespace tessera::gltf {
namespace {

// Upper bound on any one accessor, so a hostile "count" cannot make us allocate without limit.
constexpr std::size_t kMaxAccessorElements = std::size_t{1} << 28;
// An accessor without a bufferView is all zeros (plus sparse values): its count is not
// bounded by any data in the file, so it gets a tighter limit.
constexpr std::size_t kMaxZeroAccessorElements = std::size_t{1} << 24;

[[noreturn]] void fail(const AccessorContext& ctx, const std::string& path, const std::string& what) {
    throw InputError(ctx.file + ": " + path + ": " + what);
}

std::string accessor_path(int index) { return "accessors[" + std::to_string(index) + "]"; }

int component_size(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

// One component at `p`, converted to float (glTF 2.0 spec 3.11, "normalized" equations).
float decode(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<float>(static_cast<std::int8_t>(*p));
            return normalized ? std::max(v / 127.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const auto v = static_cast<float>(*p);
            return normalized ? v / 255.0f : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t s; std::memcpy(&s, p, 2);
            return normalized ? std::max(static_cast<float>(s) / 32767.0f, -1.0f) : static_cast<float>(s);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t s; std::memcpy(&s, p, 2);
            return normalized ? static_cast<float>(s) / 65535.0f : static_cast<float>(s);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t u; std::memcpy(&u, p, 4);
            return normalized ? static_cast<float>(static_cast<double>(u) / 4294967295.0) : static_cast<float>(u);
        }
        default: return 0.0f;
    }
}

std::uint32_t decode_index(const unsigned char* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t s; std::memcpy(&s, p, 2); return s; }
        default: { std::uint32_t u; std::memcpy(&u, p, 4); return u; }
    }
}

// A checked view of `count` elements of `element_bytes` in bufferViews[view] at `offset`.
struct Strided {
    const unsigned char* base = nullptr;
    std::size_t stride = 0;
};

Strided checked_view(const AccessorContext& ctx, const std::string& path, int view_index, std::size_t offset,
                     std::size_t count, std::size_t element_bytes, std::size_t alignment, bool allow_stride) {
    const auto& m = ctx.model;
    if (view_index < 0 || view_index >= static_cast<int>(m.bufferViews.size()))
        fail(ctx, path + ".bufferView", "index " + std::to_string(view_index) + " is out of range (the file has " +
                                            std::to_string(m.bufferViews.size()) + " bufferViews)");
    const auto& view = m.bufferViews[static_cast<std::size_t>(view_index)];
    const std::string vpath = "bufferViews[" + std::to_string(view_index) + "]";
    if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size()))
        fail(ctx, vpath + ".buffer", "index " + std::to_string(view.buffer) + " is out of range");
    const auto& buffer = m.buffers[static_cast<std::size_t>(view.buffer)];
    if (ctx.absent_buffers && static_cast<std::size_t>(view.buffer) < ctx.absent_buffers->size() &&
        !(*ctx.absent_buffers)[static_cast<std::size_t>(view.buffer)].empty())
        fail(ctx, vpath + ".buffer", "buffers[" + std::to_string(view.buffer) + "] has no data to read: " +
                                         (*ctx.absent_buffers)[static_cast<std::size_t>(view.buffer)]);
    if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
        fail(ctx, vpath + ".byteLength", "byteOffset " + std::to_string(view.byteOffset) + " + byteLength " +
                                             std::to_string(view.byteLength) + " exceeds buffers[" +
                                             std::to_string(view.buffer) + "] of " +
                                             std::to_string(buffer.data.size()) + " bytes");
    std::size_t stride = element_bytes;
    if (allow_stride && view.byteStride != 0) {
        if (view.byteStride < element_bytes || view.byteStride % alignment != 0)
            fail(ctx, vpath + ".byteStride", std::to_string(view.byteStride) + " does not fit elements of " +
                                                 std::to_string(element_bytes) + " bytes");
        stride = view.byteStride;
    }
    if (count > 0) {
        const std::size_t last = offset + (count - 1) * stride + element_bytes;
        if (offset > view.byteLength || (count - 1) > (view.byteLength - offset) / stride || last > view.byteLength)
            fail(ctx, path + ".count", std::to_string(count) + " elements from byteOffset " + std::to_string(offset) +
                                           " do not fit in " + vpath + " (" + std::to_string(view.byteLength) +
                                           " bytes)");
    }
    return {buffer.data.data() + view.byteOffset + offset, stride};
}

const tinygltf::Accessor& get_accessor(const AccessorContext& ctx, int index) {
    if (index < 0 || index >= static_cast<int>(ctx.model.accessors.size()))
        throw InputError(ctx.file + ": accessor index " + std::to_string(index) + " is out of range (the file has " +
                         std::to_string(ctx.model.accessors.size()) + " accessors)");
    const auto& a = ctx.model.accessors[static_cast<std::size_t>(index)];
    if (a.count > kMaxAccessorElements)
        fail(ctx, accessor_path(index) + ".count", std::to_string(a.count) + " exceeds the limit of " +
                                                      std::to_string(kMaxAccessorElements) + " elements");
    return a;
}

// Substitutes the sparse values into `out`; decode_value(p) reads one component at p. A
// template, so index accessors keep their exact uint32 values (a float would round past 2^24).
template <class T, class Decode>
void apply_sparse(const AccessorContext& ctx, int index, const tinygltf::Accessor& a, int components,
                  std::vector<T>& out, const Decode& decode_value) {
    const std::string path = accessor_path(index) + ".sparse";
    const auto count = static_cast<std::size_t>(std::max(a.sparse.count, 0));
    if (a.sparse.count < 1 || count > a.count) fail(ctx, path + ".count", "must be in [1, accessor count]");
    const int itype = a.sparse.indices.componentType;
    if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(ctx, path + ".indices.componentType", "must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    const auto isize = static_cast<std::size_t>(component_size(itype));
    const Strided idx = checked_view(ctx, path + ".indices", a.sparse.indices.bufferView,
                                     static_cast<std::size_t>(std::max(a.sparse.indices.byteOffset, 0)), count, isize,
                                     isize, false);
    const auto csize = static_cast<std::size_t>(component_size(a.componentType));
    const Strided val = checked_view(ctx, path + ".values", a.sparse.values.bufferView,
                                     static_cast<std::size_t>(std::max(a.sparse.values.byteOffset, 0)), count,
                                     csize * static_cast<std::size_t>(components), csize, false);
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t target = decode_index(idx.base + i * idx.stride, itype);
        if (target >= a.count)
            fail(ctx, path + ".indices", "index " + std::to_string(target) + " is past the accessor's count " +
                                             std::to_string(a.count));
        for (int c = 0; c < components; ++c)
            out[target * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
                decode_value(val.base + i * val.stride + static_cast<std::size_t>(c) * csize);
    }
}

}  // namespace

std::vector<float> read_floats(const AccessorContext& ctx, int index, int components) {
    const auto& a = get_accessor(ctx, index);
    const std::string path = accessor_path(index);
    if (tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)) != components)
        fail(ctx, path + ".type", "expected " + std::to_string(components) + " components per element");
    const int csize = component_size(a.componentType);
    if (csize == 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(ctx, path + ".componentType", std::to_string(a.componentType) + " is not allowed for vertex attributes");
    const auto ncomp = static_cast<std::size_t>(components);
    // Every bound is checked before anything is allocated: a small file cannot ask for a
    // huge array (an accessor without a bufferView is bounded by kMaxZeroAccessorElements).
    Strided v;
    if (a.bufferView >= 0)
        v = checked_view(ctx, path, a.bufferView, a.byteOffset, a.count, static_cast<std::size_t>(csize) * ncomp,
                         static_cast<std::size_t>(csize), true);
    else if (a.count > kMaxZeroAccessorElements)
        fail(ctx, path + ".count", std::to_string(a.count) + " elements without a bufferView exceeds the limit of " +
                                       std::to_string(kMaxZeroAccessorElements));
    std::vector<float> out(a.count * ncomp, 0.0f);
    if (a.bufferView >= 0) {
        for (std::size_t i = 0; i < a.count; ++i)
            for (std::size_t c = 0; c < ncomp; ++c)
                out[i * ncomp + c] = decode(v.base + i * v.stride + c * static_cast<std::size_t>(csize),
                                            a.componentType, a.normalized);
    }
    if (a.sparse.isSparse)
        apply_sparse(ctx, index, a, components, out,
                     [&](const unsigned char* p) { return decode(p, a.componentType, a.normalized); });
    return out;
}

std::vector<std::uint32_t> read_indices(const AccessorContext& ctx, int index) {
    const auto& a = get_accessor(ctx, index);
    const std::string path = accessor_path(index);
    if (a.type != TINYGLTF_TYPE_SCALAR) fail(ctx, path + ".type", "indices must be SCALAR");
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(ctx, path + ".componentType", "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    const auto csize = static_cast<std::size_t>(component_size(a.componentType));
    Strided v;
    if (a.bufferView >= 0)
        v = checked_view(ctx, path, a.bufferView, a.byteOffset, a.count, csize, csize, false);
    else if (a.count > kMaxZeroAccessorElements)
        fail(ctx, path + ".count", std::to_string(a.count) + " indices without a bufferView exceeds the limit of " +
                                       std::to_string(kMaxZeroAccessorElements));
    std::vector<std::uint32_t> out(a.count, 0u);
    if (a.bufferView >= 0) {
        for (std::size_t i = 0; i < a.count; ++i) out[i] = decode_index(v.base + i * v.stride, a.componentType);
    }
    if (a.sparse.isSparse) {
        apply_sparse(ctx, index, a, 1, out, [&](const unsigned char* p) { return decode_index(p, a.componentType); });
    }
    return out;
}

}  // namespace tessera::gltf
