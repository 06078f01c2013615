// fishsim render: a scenario drawn headless (EGL surfaceless) to a PNG at one time, or to an MP4
// video (frames piped to ffmpeg), and/or the top-view trajectory plot.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "fish/config/scenario.h"
#include "fish/render/gl/egl_context.h"
#include "fishsim/cli_options.h"
#include "fishsim/commands.h"
#include "fishsim/display_commands.h"
#include "fishsim/display_options.h"
#include "fishsim/fish_painter.h"
#include "fishsim/live_sim.h"
#include "fishsim/trajectory_plot.h"
#include "fishsim/video_writer.h"

namespace fishsim {
namespace {

// SIGINT / SIGTERM while a video is made: the frames so far are finished as a shorter MP4 and
// moved into place, exit 130 (143 for SIGTERM). ffmpeg runs in a session of its own
// (VideoWriter), so a terminal's Ctrl-C reaches fishsim only. Outside the video loop the signals
// keep their default action (a picture or plot in progress is not written: PNGs are written under
// a temporary name).
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "the handler only stores to a lock-free atomic");
extern "C" void OnRenderStopSignal(int sig) { g_stop_signal.store(sig); }

struct RenderArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string png, video, plot;
  double time_s = -1;      // < 0: the scenario's end
  double duration_s = -1;  // < 0: the whole scenario
  double fps = 30;
  bool fps_given = false;
  bool quiet = false;
  DisplayOptions display;
};

// The folder a file will be written into must exist (checked before any work).
bool ParentExists(const std::string& path, const char* option) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    std::cerr << "fishsim render: " << option << " " << path << ": is a folder; give a file name\n";
    return false;
  }
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    std::cerr << "fishsim render: " << option << " " << path << ": the folder " << parent.string()
              << " does not exist\n";
    return false;
  }
  return true;
}

// Wall time of a frame's parts, summed over the frames.
struct FrameClock {
  double step_s = 0, draw_s = 0, write_s = 0;
  std::chrono::steady_clock::time_point t;
  void Start() { t = std::chrono::steady_clock::now(); }
  // Adds the time since the last Start or Lap to *part.
  void Lap(double* part) {
    const auto now = std::chrono::steady_clock::now();
    *part += std::chrono::duration<double>(now - t).count();
    t = now;
  }
  std::string Describe(int frames) const {
    char s[160];
    std::snprintf(s, sizeof s, "stepping %.1f ms, drawing and reading back %.1f ms, ffmpeg %.1f ms",
                  1e3 * step_s / frames, 1e3 * draw_s / frames, 1e3 * write_s / frames);
    return s;
  }
};

void Progress(int done, int total, double wall_s) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::fprintf(stderr, "\rrender: [%.*s%*s] %3d%%  frame %d/%d  %.1f frames/s", filled,
               "##############################", kWidth - filled, "",
               total > 0 ? 100 * done / total : 100, done, total, wall_s > 0 ? done / wall_s : 0.0);
}

int Run(RenderArgs& a) {
  if (a.png.empty() && a.video.empty() && a.plot.empty()) {
    std::cerr << "fishsim render: nothing to write: give --png FILE, --video FILE.mp4 and/or "
                 "--plot FILE (see fishsim render --help)\n";
    return kExitBadInput;
  }
  // Options that only one output uses are refused without it, so none is silently ignored.
  if (a.time_s >= 0 && a.png.empty()) {
    std::cerr << "fishsim render: --time sets the moment of --png; give --png FILE\n";
    return kExitBadInput;
  }
  if ((a.duration_s >= 0 || a.fps_given) && a.video.empty()) {
    std::cerr << "fishsim render: --duration and --fps are for --video; give --video FILE.mp4\n";
    return kExitBadInput;
  }
  if (!a.video.empty() && std::filesystem::path(a.video).extension() != ".mp4") {
    std::cerr << "fishsim render: --video " << a.video
              << ": the file must end in .mp4 (H.264 in MP4)\n";
    return kExitBadInput;
  }
  auto sc = fish::config::LoadScenarioFile(a.scenario, a.sets);
  if (!sc.ok()) {
    std::cerr << sc.error().message << "\n";
    return kExitBadInput;
  }
  PrintScenarioWarnings(sc.value());
  const double duration = sc.value().simulation.duration_s;
  if (a.time_s > duration) {
    std::cerr << "fishsim render: --time " << a.time_s << " is after the scenario's end ("
              << "simulation.duration = " << duration << " s)\n";
    return kExitBadInput;
  }
  if (a.duration_s > duration) {
    std::cerr << "fishsim render: --duration " << a.duration_s << " is longer than the scenario ("
              << "simulation.duration = " << duration << " s)\n";
    return kExitBadInput;
  }
  if (!ResolveDisplayOptions(a.display, "render")) return kExitBadInput;
  if (!a.video.empty() && (a.display.width % 2 != 0 || a.display.height % 2 != 0)) {
    std::cerr << "fishsim render: --size " << a.display.size
              << ": a video needs an even width and height (H.264, yuv420p)\n";
    return kExitBadInput;
  }
  for (auto [path, option] :
       {std::pair{&a.png, "--png"}, std::pair{&a.video, "--video"}, std::pair{&a.plot, "--plot"}})
    if (!path->empty() && !ParentExists(*path, option)) return kExitBadInput;
  if (!a.video.empty()) {
    const std::string why = VideoWriter::Check();
    if (!why.empty()) {
      std::cerr << "fishsim render: --video: " << why << "\n";
      return kExitBadInput;
    }
  }

  auto live = LiveSim::Create(sc.value());
  if (!live.ok()) {
    std::cerr << live.error().message << "\n";
    return kExitBadInput;
  }
  LiveSim& sim = live.value();
  std::shared_ptr<fish::render::gl::EglContext> context;
  std::unique_ptr<FishPainter> painter;
  std::unique_ptr<fish::render::gl::OffscreenTarget> target;
  if (!a.png.empty() || !a.video.empty()) {
    auto c = fish::render::gl::EglContext::Create();
    if (!c.ok()) {
      std::cerr << "fishsim render: " << c.error().message << "\n";
      return kExitBadInput;
    }
    context = c.value();
    painter = FishPainter::Create(sim, a.display);
    if (!painter) return kExitBadInput;
    // One target serves both outputs: multisampled when only a picture is made.
    const int samples = a.display.samples > 0 ? a.display.samples : (a.video.empty() ? 4 : 1);
    auto t = fish::render::gl::OffscreenTarget::Create(a.display.width, a.display.height, samples);
    if (!t.ok()) {
      std::cerr << "fishsim render: " << t.error().message << "\n";
      return kExitBadInput;
    }
    target = std::move(t.value());
  }
  auto diverged = [&](const std::string& failure) {
    std::cerr << "\nfishsim render: the simulation diverged at t = " << sim.state().time
              << " s: " << failure << "\n";
    return kExitDiverged;
  };

  if (!a.video.empty()) {
    const double length = a.duration_s >= 0 ? a.duration_s : duration;
    const int frames = std::max(1, static_cast<int>(std::floor(length * a.fps + 1e-9)) + 1);
    VideoWriter writer;
    std::string why = writer.Open(a.video, a.display.width, a.display.height, a.fps);
    if (!why.empty()) {
      std::cerr << "fishsim render: --video " << a.video << ": " << why << "\n";
      return kExitBadInput;
    }
    std::vector<std::uint8_t> rgb;
    const auto wall0 = std::chrono::steady_clock::now();
    FrameClock clock;  // stepping, drawing (with the read-back) and the pipe to ffmpeg
    std::signal(SIGINT, OnRenderStopSignal);
    std::signal(SIGTERM, OnRenderStopSignal);
    int written_frames = 0;
    for (int f = 0; f < frames && g_stop_signal.load() == 0; ++f) {
      clock.Start();
      const std::string failure = sim.AdvanceTo(f / a.fps);
      clock.Lap(&clock.step_s);
      if (!failure.empty()) {
        writer.Abort();
        return diverged(failure);
      }
      target->Bind();
      painter->Paint(sim, painter->ViewCamera(sim), a.display.width, a.display.height);
      target->ReadRgbBottomUp(&rgb);
      clock.Lap(&clock.draw_s);
      const bool written = writer.Write(rgb);
      clock.Lap(&clock.write_s);
      if (!written) {
        writer.Abort();
        std::cerr << "\nfishsim render: --video " << a.video
                  << ": ffmpeg stopped accepting frames\n";
        return kExitBadInput;
      }
      ++written_frames;
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (!a.quiet && (f % 5 == 0 || f + 1 == frames)) Progress(f + 1, frames, wall);
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (const int sig = g_stop_signal.load(); sig != 0) {
      if (!a.quiet) std::fprintf(stderr, "\n");
      if (written_frames == 0) {
        writer.Abort();
        std::cerr << "fishsim render: interrupted before the first frame; no video written\n";
      } else if (why = writer.Finish(); !why.empty()) {
        std::cerr << "fishsim render: interrupted; --video " << a.video << ": " << why << "\n";
      } else {
        std::cerr << "fishsim render: interrupted after " << written_frames << " of " << frames
                  << " frames; " << a.video << " holds them (" << (written_frames - 1) / a.fps
                  << " s simulated)\n";
      }
      return sig == SIGTERM ? 143 : 130;
    }
    why = writer.Finish();
    if (!a.quiet) std::fprintf(stderr, "\n");
    if (!why.empty()) {
      std::cerr << "fishsim render: --video " << a.video << ": " << why << "\n";
      return kExitBadInput;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::cout << "video: " << a.video << " (" << frames << " frames, " << a.display.width << "x"
              << a.display.height << " at " << a.fps << " fps, " << length << " s simulated, "
              << wall << " s wall)\n";
    std::cout << "video: " << sim.size() << " fish, " << frames / wall << " frames/s; per frame "
              << clock.Describe(frames) << "\n";
    if (!a.png.empty() || !a.plot.empty()) sim.Reset();
  }

  if (!a.png.empty()) {
    const double t = a.time_s >= 0 ? a.time_s : duration;
    const std::string failure = sim.AdvanceTo(t);
    if (!failure.empty()) return diverged(failure);
    target->Bind();
    const fish::render::Camera camera = painter->ViewCamera(sim);
    painter->Paint(sim, camera, a.display.width, a.display.height);
    auto w = fish::render::WritePng(a.png, target->ReadImage());
    if (!w.ok()) {
      std::cerr << "fishsim render: --png " << w.error().message << "\n";
      return kExitBadInput;
    }
    std::cout << "png: " << a.png << " (t = " << sim.state().time << " s, " << a.display.width
              << "x" << a.display.height << ", view " << a.display.view << ")\n";
    if (sim.size() > 1)
      std::cout << "png: " << sim.size() << " fish, " << painter->fish_drawn() << " in view, "
                << painter->triangles() << " skin triangles, camera "
                << (camera.eye - camera.target).norm() / sim.model().body_length
                << " body lengths from the centre\n";
  }

  if (!a.plot.empty()) {
    sim.Reset();
    const std::string failure = sim.AdvanceTo(duration);
    if (!failure.empty()) return diverged(failure);
    auto w = fish::render::WritePng(
        a.plot, PlotTrajectory(sim, a.display.width, a.display.height,
                               std::filesystem::path(a.scenario).filename().string()));
    if (!w.ok()) {
      std::cerr << "fishsim render: --plot " << w.error().message << "\n";
      return kExitBadInput;
    }
    std::cout << "plot: " << a.plot << "\n";
  }
  return kExitOk;
}

}  // namespace

void RegisterRender(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("render", kRenderDescription);
  auto a = std::make_shared<RenderArgs>();
  cmd->add_option("SCENARIO", a->scenario, "scenario file (.yaml)")->required();
  cmd->add_option("--set", a->sets, "override a scenario value, KEY.PATH=VALUE (as in run)")
      ->take_all();
  cmd->add_option("--png", a->png, "write the picture at --time to this PNG file");
  cmd->add_option("--time", a->time_s, "simulated time of the --png picture, s (default: the end)")
      ->check(NonNegative());
  cmd->add_option("--video", a->video,
                  "write an H.264 MP4 video (ffmpeg) of the scenario from t = 0 to this file");
  cmd->add_option("--fps", a->fps, "video frames per simulated second")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  cmd->add_option("--duration", a->duration_s,
                  "simulated seconds of video (default: the whole scenario)")
      ->check(Positive());
  cmd->add_option("--plot", a->plot,
                  "write a top-view plot of the whole run's path (heading ticks every second, "
                  "turns marked) to this PNG file, at --size");
  cmd->add_flag("--quiet", a->quiet, "no progress bar");
  AddDisplayOptions(cmd, a->display);
  cmd->callback([a, cmd, exit_code] {
    a->fps_given = cmd->count("--fps") > 0;
    *exit_code = Run(*a);
  });
}

}  // namespace fishsim
