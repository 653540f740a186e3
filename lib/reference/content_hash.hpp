// A 128-bit digest of the data a reference image depends on, the key of the result cache.
// Not cryptographic: it only has to make accidental collisions between scenes, cameras
// and settings that a benchmark renders practically impossible.
#ifndef ANTUMBRA_REFERENCE_CONTENT_HASH_HPP
#define ANTUMBRA_REFERENCE_CONTENT_HASH_HPP

#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/mat4x4.hpp>

namespace antumbra::reference {

struct Digest {
    uint64_t high = 0;
    uint64_t low = 0;
    std::string hex() const;  // 32 lowercase hex digits
    bool operator==(const Digest& other) const { return high == other.high && low == other.low; }
    bool operator!=(const Digest& other) const { return !(*this == other); }
};

// Two independent 64-bit lanes over 8-byte words, each word first scrambled by
// splitmix64's finalizer, the word count folded in at the end. A byte run is padded to
// whole words, so callers hash an array's size before its bytes: that keeps different
// splits of the same bytes apart.
class ContentHasher {
public:
    ContentHasher& bytes(const void* data, size_t size);
    ContentHasher& u64(uint64_t value);
    ContentHasher& f64(double value);  // by bit pattern, with -0.0 folded into 0.0
    ContentHasher& mat4(const glm::dmat4& m);
    ContentHasher& text(const std::string& s);
    ContentHasher& digest(const Digest& d);
    Digest finish() const;

private:
    void word(uint64_t w);
    uint64_t lane_a_ = 0x6A09E667F3BCC908ull;
    uint64_t lane_b_ = 0xBB67AE8584CAA73Bull;
    uint64_t length_ = 0;
};

}  // namespace antumbra::reference

#endif
