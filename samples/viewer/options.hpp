// The viewer's command line, and the scripted input the tests drive it with.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace viewer {

// `--at FRAME:VERB[=ARGUMENT]`: what a person would do, at a frame, so a test under Xvfb
// can drive the window without a person: technique=NAME, compare=NAME (wipe against NAME),
// side-by-side[=off],
// ao=NAME, light=TYPE (add one), param=NAME=VALUE (of the shown technique; enum values
// by label or number), resize=WxH, iconify, restore, accuracy, screenshot=FILE,
// mouse=X,Y[,down|up] (the left button, in window coordinates; mouse=off gives the mouse
// back), plan=exact|max_error[:FRACTION]|budget_ms[:MS] (the planner shows the shadows, with
// that policy). With --frames, frame 0 prints where each light's handles are, and the
// planner's decisions are printed whenever they change.
struct ScriptedAction {
    int frame = 0;
    std::string verb;
    std::string argument;
};

struct Options {
    std::string scene_file;      // --scene FILE.glb (default: the built-in scene)
    std::string technique;       // --technique NAME: the first technique shown ("planner": the planner)
    std::string compare;         // --compare NAME: wipe between --technique and NAME
    bool side_by_side = false;   // --side-by-side: the comparison in two half views instead
    std::string screenshot;      // --screenshot FILE.png: saved after the last frame
    std::string record;          // --record FILE.csv: one row per frame
    int frames = -1;             // --frames N: render N frames and exit (-1 = until closed)
    int width = 1280, height = 720;  // --size WxH: the window, in screen coordinates
    bool demo = false;           // --demo: the scripted camera, light and technique tour
    bool accuracy = false;       // --accuracy: compute the error overlay once at start
    bool print_widgets = false;  // --print-widgets: the widget chosen for every parameter, on stdout
    std::vector<ScriptedAction> actions;
};

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

extern const char* const kUsage;

// Throws UsageError naming the bad argument.
Options parse_options(int argc, char** argv);

}  // namespace viewer
