#pragma once
// fishsim render and fishsim view live in the display module, lib/fishsim/libfishsim_display.so
// (display_entry.cpp), with the GL, EGL, GLFW and Dear ImGui libraries they need: linked into the
// program, those libraries cost every start about 2 ms (docs/results.md, "fishsim run end to
// end"), although no other subcommand uses them. The program registers both subcommands by name
// and description only and hands their arguments to the module (cmd_display.cpp), which parses
// them with the full options (cmd_render.cpp, cmd_view.cpp).

namespace fishsim {

/// render's description, in `fishsim --help` and `fishsim render --help`.
inline constexpr const char* kRenderDescription =
    "draw a scenario headless (no display or GPU needed: Mesa's EGL surfaceless platform):\n"
    "a PNG of one moment (--png, at --time), an MP4 video (--video, frames at --fps piped to\n"
    "ffmpeg) and/or a top-view plot of the path (--plot). The camera keeps the centre of mass\n"
    "in the middle; with several fish every fish is drawn, the views frame the whole school\n"
    "(follow follows fish 0) and the plot shows every path. Exit 0 done, 2 bad input (nothing\n"
    "is written), 3 the simulation diverged.";
/// view's description, in `fishsim --help` and `fishsim view --help`.
inline constexpr const char* kViewDescription =
    "play a scenario in a window in real time (the scenario's fixed dt), steering the fish\n"
    "with the keys: left/right turn by the panel's angle, up/down swim speed, space pause,\n"
    ". one step, W wireframe, F fins, T texture, N nodes and units, C camera follows, R\n"
    "reset, S save, Esc quit; drag to orbit, wheel to zoom. The panel shows speed, heading and "
    "the\n"
    "muscle activations and edits the controller; its save button writes a scenario that\n"
    "fishsim run accepts. With several fish every fish is drawn, the camera orbits the whole\n"
    "school (C follows fish 0) and the keys, buttons and sliders steer fish 0; the panel shows\n"
    "the fish count. Needs a display (or xvfb-run).";

/// The module's entry, exported as "FishsimDisplayMain": runs `argv[0] render|view ARGS...` as
/// the program would and returns the exit status.
using DisplayMainFn = int (*)(int argc, const char* const* argv);

}  // namespace fishsim
