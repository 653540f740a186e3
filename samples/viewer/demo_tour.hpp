// --demo: a scripted tour through the scene, the thesis's automatic demo. Shots of a few
// seconds each: the camera orbits and dips, the first light circles the scene, each shot
// shows the next shadow technique and every third shot wipes it against the one after.
#pragma once

#include <vector>

namespace viewer {

struct TourPose {
    double azimuth = 0.0, elevation = 0.0, zoom = 1.0;  // orbit camera (radians, scale)
    double light_turn = 0.0;  // radians the first light has turned about the vertical axis
    int technique = -1;       // index into the technique set
    int compare = -1;         // the technique right of the wipe, -1 = no wipe
    int shot = 0;
};

class DemoTour {
public:
    // `techniques`: indices of the shadow techniques to show, in order (may be empty).
    explicit DemoTour(std::vector<int> techniques, double seconds_per_shot = 4.0);
    // One pass through every technique (at least three shots).
    double length_s() const;
    // The pose at tour time t seconds (the tour repeats).
    TourPose at(double t) const;

private:
    std::vector<int> techniques_;
    double shot_s_;
};

}  // namespace viewer
