#include "reference/content_hash.hpp"

#include <cstring>

namespace antumbra::reference {
namespace {

uint64_t scramble(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

uint64_t rotate_left(uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }

}  // namespace

std::string Digest::hex() const {
    static const char digits[] = "0123456789abcdef";
    std::string out(32, '0');
    for (int i = 0; i < 16; ++i) {
        out[size_t(i)] = digits[(high >> (60 - 4 * i)) & 0xF];
        out[size_t(16 + i)] = digits[(low >> (60 - 4 * i)) & 0xF];
    }
    return out;
}

void ContentHasher::word(uint64_t w) {
    lane_a_ = rotate_left(lane_a_ ^ scramble(w), 29) * 0x9FB21C651E98DF25ull;
    lane_b_ = rotate_left(lane_b_ + scramble(w ^ 0xD6E8FEB86659FD93ull), 31) * 0xC2B2AE3D27D4EB4Full;
    ++length_;
}

ContentHasher& ContentHasher::bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    while (size >= 8) {
        uint64_t w;
        std::memcpy(&w, p, 8);
        word(w);
        p += 8;
        size -= 8;
    }
    if (size > 0) {
        uint64_t w = 0;
        std::memcpy(&w, p, size);
        word(w ^ (uint64_t(size) << 56));
    }
    return *this;
}

ContentHasher& ContentHasher::u64(uint64_t value) {
    word(value);
    return *this;
}

ContentHasher& ContentHasher::f64(double value) {
    if (value == 0.0) value = 0.0;
    uint64_t bits;
    std::memcpy(&bits, &value, 8);
    word(bits);
    return *this;
}

ContentHasher& ContentHasher::mat4(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) f64(m[c][r]);
    return *this;
}

ContentHasher& ContentHasher::text(const std::string& s) {
    u64(s.size());
    return bytes(s.data(), s.size());
}

ContentHasher& ContentHasher::digest(const Digest& d) {
    word(d.high);
    word(d.low);
    return *this;
}

Digest ContentHasher::finish() const {
    Digest d;
    d.high = scramble(lane_a_ ^ scramble(length_));
    d.low = scramble(lane_b_ ^ scramble(~length_));
    return d;
}

}  // namespace antumbra::reference
