#include "options.hpp"

#include <cstdlib>

namespace viewer {

const char* const kUsage =
    "usage: antumbra-viewer [--scene FILE.glb] [--technique NAME] [--compare NAME [--side-by-side]] [--demo]\n"
    "                       [--frames N] [--size WxH] [--screenshot FILE.png] [--record FILE.csv]\n"
    "                       [--accuracy] [--print-widgets] [--at FRAME:VERB[=ARG]]...\n"
    "  --compare     a second technique: a wipe, or with --side-by-side two half views of one camera\n"
    "  --demo        a scripted tour of camera, lights and techniques (with --frames N it fits N frames)\n"
    "  --record      per frame: technique, settings, frame ms and per-pass GPU ms as CSV\n"
    "  --accuracy    trace the reference for the first view and show the error overlay\n"
    "  --print-widgets  print the widget generated for every parameter of every plugin\n"
    "  --technique   NAME, or `planner`: the planner chooses per light (policy: --at 0:plan=...)\n"
    "  --at          scripted input: technique=NAME compare=NAME ao=NAME light=TYPE resize=WxH\n"
    "                iconify restore accuracy screenshot=FILE\n"
    "                plan=exact|max_error[:FRACTION]|budget_ms[:MS] (the planner, with that policy)\n"
    "keys: Tab/Shift-Tab technique, A accuracy overlay, W wipe, F12 or P screenshot, Esc quit;\n"
    "mouse: left-drag orbits (or drags a light handle), wheel zooms\n";

namespace {

int to_int(const std::string& text, const std::string& what) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0') throw UsageError(what + " wants an integer, got '" + text + "'");
    return int(v);
}

void parse_size(const std::string& text, int& w, int& h, const std::string& what) {
    const size_t x = text.find('x');
    if (x == std::string::npos) throw UsageError(what + " wants WxH, got '" + text + "'");
    w = to_int(text.substr(0, x), what);
    h = to_int(text.substr(x + 1), what);
    if (w < 1 || h < 1) throw UsageError(what + " wants sizes >= 1, got '" + text + "'");
}

}  // namespace

Options parse_options(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(a + " needs a value");
            return argv[++i];
        };
        if (a == "--scene") o.scene_file = value();
        else if (a == "--technique") o.technique = value();
        else if (a == "--compare") o.compare = value();
        else if (a == "--side-by-side") o.side_by_side = true;
        else if (a == "--screenshot") o.screenshot = value();
        else if (a == "--record") o.record = value();
        else if (a == "--frames") o.frames = to_int(value(), "--frames");
        else if (a == "--size") parse_size(value(), o.width, o.height, "--size");
        else if (a == "--demo") o.demo = true;
        else if (a == "--accuracy") o.accuracy = true;
        else if (a == "--print-widgets") o.print_widgets = true;
        else if (a == "--at") {
            const std::string s = value();
            const size_t colon = s.find(':');
            if (colon == std::string::npos) throw UsageError("--at wants FRAME:VERB[=ARG], got '" + s + "'");
            ScriptedAction act;
            act.frame = to_int(s.substr(0, colon), "--at");
            const std::string rest = s.substr(colon + 1);
            const size_t eq = rest.find('=');
            act.verb = rest.substr(0, eq);
            if (eq != std::string::npos) act.argument = rest.substr(eq + 1);
            static const char* const verbs[] = {"technique", "compare", "ao",      "light",      "resize",
                                                "iconify",   "restore", "accuracy", "screenshot", "param", "mouse", "side-by-side", "plan"};
            bool known = false;
            for (const char* v : verbs) known = known || act.verb == v;
            if (!known) throw UsageError("--at: unknown action '" + act.verb + "'");
            if (act.verb == "resize") {
                int w = 0, h = 0;
                parse_size(act.argument, w, h, "--at resize");
            }
            o.actions.push_back(act);
        } else if (a == "--help" || a == "-h") {
            throw UsageError("");
        } else {
            throw UsageError("unknown argument '" + a + "'");
        }
    }
    if (o.frames == 0 || o.frames < -1) throw UsageError("--frames wants N >= 1");
    return o;
}

}  // namespace viewer
