// What a reference render may vary besides scene, camera and light.
#ifndef ANTUMBRA_REFERENCE_SETTINGS_HPP
#define ANTUMBRA_REFERENCE_SETTINGS_HPP

#include <cstdint>

namespace antumbra::reference {

struct Settings {
    // Light samples per pixel for area lights, rounded to the nearest square k * k
    // (stratified), at least 1.
    int area_samples = 256;
    // Hemisphere samples per pixel for ambient occlusion, rounded the same way.
    int ao_samples = 256;
    // Ambient occlusion counts occluders up to this distance from the surface point: the
    // same radius the SSAO technique is given. > 0; +infinity is allowed.
    double ao_radius = 1.0;
    // Seeds the per-pixel random streams; the same seed gives the same image on any
    // number of threads.
    uint64_t seed = 1;
    // Worker threads; 0 = std::thread::hardware_concurrency().
    int threads = 0;
    // A progress line on stderr during renders longer than a second, shown only when
    // stderr is a terminal.
    bool progress = true;
    // One line on stderr after each render: what was traced, rays, time, rays per second.
    bool print_summary = false;
};

}  // namespace antumbra::reference

#endif
