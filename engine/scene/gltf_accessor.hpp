#pragma once
// Reading glTF accessors into plain arrays, with every bound checked before a byte is read.
// Handles all component types, `normalized`, byteStride and sparse substitution
// (glTF 2.0 spec, sections 3.6.2 "Accessors" and 3.6.2.3 "Sparse Accessors").
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace tessera::gltf {

struct AccessorContext {
    const tinygltf::Model& model;
    std::string file;  // for messages: "<file>: accessors[3].count: ..."
    const std::vector<std::string>* absent_buffers = nullptr;  // per buffer: why it has no data ("" if it has)
};

// Reads accessor `index` as `components` floats per element. Integer components are
// converted as glTF prescribes: normalized ones to [0, 1] / [-1, 1], others as plain values.
std::vector<float> read_floats(const AccessorContext& ctx, int index, int components);

// Reads an index accessor (UNSIGNED_BYTE/SHORT/INT, SCALAR).
std::vector<std::uint32_t> read_indices(const AccessorContext& ctx, int index);

}  // namespace tessera::gltf
