// The base of a technique that counts shadow volumes (volumes, hybrid): it owns the
// VolumeRenderer, and its prepare brings the light-dependent state up to date through the
// technique's update(), reporting stats->cached when nothing had to be issued.
#pragma once

#include "volumes/volume_renderer.hpp"

#include "plugin/technique_base.hpp"

namespace antumbra::volumes {

class VolumeTechnique : public plugin::Technique {
public:
    using Technique::Technique;

protected:
    // What depends on the light and the casters only; `issued` is set when GL work was done.
    virtual antumbra_status update(const antumbra_call& call, bool& issued) = 0;

    antumbra_status prepare(const antumbra_call& call) final {
        bool issued = false;
        const antumbra_status st = update(call, issued);
        if (st == ANTUMBRA_OK && !issued && call.stats) call.stats->cached = 1;
        return st;
    }

    VolumeRenderer volumes_;
};

}  // namespace antumbra::volumes
