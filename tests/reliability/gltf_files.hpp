// Small glTF files written by the tests: one triangle with chosen indices and node layout,
// for inputs that must be refused with a message (bad indices, cycles, empty accessors).
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace reliability {

inline std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = (uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0u) |
                           (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0u);
        out += k[(n >> 18) & 63];
        out += k[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? k[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? k[n & 63] : '=';
    }
    return out;
}

// A mesh "triangle" of three positions and `indices` (uint32; an empty list makes an index
// accessor of count 0), and `nodes` as a JSON member (default: one node with the mesh).
inline void write_triangle_gltf(const std::string& path, const std::vector<uint32_t>& indices,
                                const std::string& nodes = R"("nodes": [{"mesh": 0}])") {
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::vector<unsigned char> bytes(sizeof positions + indices.size() * 4);
    std::memcpy(bytes.data(), positions, sizeof positions);
    if (!indices.empty()) std::memcpy(bytes.data() + sizeof positions, indices.data(), indices.size() * 4);
    std::ofstream out(path);
    out << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], )" << nodes << R"(,
  "meshes": [{"name": "triangle", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": )" << bytes.size() << R"(, "uri": "data:application/octet-stream;base64,)" << base64(bytes) << R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": )" << indices.size() * 4 << R"(}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5125, "count": )" << indices.size() << R"(, "type": "SCALAR"}]})";
}

}  // namespace reliability
