// The frame every shadow-map technique follows: prepare brings the map up to date (or
// finds it still valid and issues nothing), render does the same and then the screen pass
// into the host's output. A technique supplies the two steps.
#pragma once

#include "plugin/technique_base.hpp"

#include <optional>
#include <string>

namespace antumbra::shadow {

class MapTechnique : public plugin::Technique {
public:
    using Technique::Technique;

protected:
    antumbra_status prepare(const antumbra_call& call) final { return update_map(call); }
    antumbra_status render(const antumbra_call& call) final;

    // Draws the map unless it is still valid (then sets call.stats->cached).
    virtual antumbra_status update_map(const antumbra_call& call) = 0;
    // The screen pass, into the bound output (viewport = frame viewport, red only).
    virtual bool resolve(const antumbra_call& call, std::string& error) = 0;
};

// The key of the map last drawn: reuse() tells whether a new key finds it still valid.
template <class Key>
class MapCache {
public:
    bool reuse(const Key& key, antumbra_stats* stats) const {
        if (!key_ || !(*key_ == key)) return false;
        if (stats) stats->cached = 1;
        return true;
    }
    void store(const Key& key) { key_ = key; }
    void invalidate() { key_.reset(); }

private:
    std::optional<Key> key_;
};

}  // namespace antumbra::shadow
