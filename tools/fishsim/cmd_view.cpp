// fishsim view: the interactive viewer (GLFW window, Dear ImGui panel). The only place GLFW is
// used (docs/architecture.md section 1). The simulation runs in real time with the scenario's fixed
// dt; keys steer the fish as in Tu's system (left/right turn by the panel's angle, up/down speed);
// with several fish every fish is drawn, the camera orbits the school and the keys steer fish 0.

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "fish/config/scenario.h"
#include "fish/render/gl/renderer.h"
#include "fishsim/cli_options.h"
#include "fishsim/commands.h"
#include "fishsim/display_commands.h"
#include "fishsim/display_options.h"
#include "fishsim/fish_painter.h"
#include "fishsim/live_sim.h"
#include "fishsim/school_camera.h"

namespace fishsim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Most wall time spent stepping per frame in real time, s (a school of 100 fish under
// Lighthill's water at dt 0.5 ms would otherwise spend 0.2 s a frame catching up).
constexpr double kMaxStepWallS = 0.02;

// Wall seconds since t.
double SecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct ViewArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string save = "view_scenario.yaml";
  bool keep_base = false;
  std::string screenshot;
  std::string keys;
  int frames = 0;  // 0 = until the window closes
  double turn_angle_deg = 90;
  DisplayOptions display;
};

// Everything the keys and the panel change.
struct ViewerState {
  bool paused = false;
  bool step_once = false;
  bool follow = false;
  bool quit = false;
  double turn_angle_deg = 90;
  double speed_command = 0.6;
  double azimuth = 0.0, elevation = 0.25;  // radians
  // Body lengths: the orbit's (around the school with several fish) and, with several fish,
  // the follow camera's (around fish 0); one fish uses distance for both.
  double distance = 1.6, follow_distance = 1.6;
  std::string message;
};

// Wall time of the frames' parts, summed.
struct ViewClock {
  double step_s = 0, draw_s = 0;  // s
};

struct Viewer {
  LiveSim* sim = nullptr;
  FishPainter* painter = nullptr;
  ViewerState v;
  std::string save_path;
  std::string save_over;  // --keep-base: the file saved over (base:), else ""
  double last_x = 0, last_y = 0;
  bool dragging = false;
  bool save_failed = false;

  // One key, by name: the same handler serves GLFW and --keys.
  void Key(const std::string& k) {
    auto& c = sim->controller();
    const double t = sim->state().time;
    auto& d = painter->draw();
    if (k == "left" || k == "right") {
      fish::sim::ScheduleEntry e;
      e.action = fish::sim::Action::kTurn;
      e.direction = k == "left" ? fish::sim::Side::kLeft : fish::sim::Side::kRight;
      e.angle_deg = v.turn_angle_deg;
      c.Command(e, t);
      v.message = "turn " + k + " " + std::to_string(static_cast<int>(v.turn_angle_deg)) + " deg";
    } else if (k == "up" || k == "down") {
      v.speed_command = std::clamp(v.speed_command + (k == "up" ? 0.1 : -0.1), 0.0, 1.0);
      fish::sim::ScheduleEntry e;
      e.action = fish::sim::Action::kSwim;
      e.speed = v.speed_command;
      c.Command(e, t);
      v.message = "swim speed command " + std::to_string(v.speed_command).substr(0, 4);
    } else if (k == "space") {
      v.paused = !v.paused;
    } else if (k == ".") {
      v.paused = true;
      v.step_once = true;
    } else if (k == "w") {
      d.wireframe = !d.wireframe;
    } else if (k == "f") {
      d.fins = !d.fins;
    } else if (k == "t") {
      d.texture = !d.texture;
    } else if (k == "n") {
      d.nodes = !d.nodes;
    } else if (k == "c") {
      v.follow = !v.follow;
    } else if (k == "r") {
      sim->Reset();
      v.message = "reset";
    } else if (k == "s") {
      SaveYaml();
    } else if (k == "escape") {
      v.quit = true;
    }
  }

  // Orbits the school (several fish, not following) or fish 0.
  bool OrbitsSchool() const { return sim->size() > 1 && !v.follow; }
  // The distance the wheel zooms, body lengths.
  double& Distance() { return sim->size() > 1 && v.follow ? v.follow_distance : v.distance; }

  fish::render::Camera Camera() {
    const double L = sim->model().body_length;
    // Following: the orbit's azimuth is measured from behind the fish's heading.
    const double az = v.follow ? v.azimuth - sim->yaw() - 0.5 * std::numbers::pi : v.azimuth;
    const fish::sim::Vec3 focus = OrbitsSchool() ? BoundSchool(*sim).center : sim->center_of_mass();
    return fish::render::OrbitCamera(focus, az, v.elevation, Distance() * L);
  }

  void SaveYaml() {
    fish::config::ScenarioDef s = sim->scenario();
    s.controller = sim->controller().params();
    // The text first, so a scenario that cannot be saved over its base leaves no file.
    auto text = save_over.empty() ? fish::sim::Result<std::string>(fish::config::ScenarioToYaml(s))
                                  : fish::config::ScenarioToYamlOverBase(s, save_over, save_path);
    if (!text.ok()) {
      v.message = text.error().message;
      save_failed = true;
      return;
    }
    const std::string tmp = save_path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::trunc);
      out << "# Saved by fishsim view; run it with: fishsim run " << save_path << "\n"
          << text.value();
      if (!out.flush()) {
        v.message = "cannot write " + tmp;
        save_failed = true;
        return;
      }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, save_path, ec);
    v.message = ec ? "cannot write " + save_path : "saved " + save_path;
    if (ec) save_failed = true;
  }

  void Panel() {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("fishsim");
    ImGui::PushItemWidth(170);
    const fish::sim::FishState& s = sim->state();
    if (sim->size() > 1)
      ImGui::TextWrapped(
          "%d fish (%d drawn, %lld triangles); keys, buttons and sliders steer "
          "fish 0, the figures below are fish 0's",
          sim->size(), painter->fish_drawn(), painter->triangles());
    ImGui::Text("t = %.2f s   %s", s.time, fish::sim::ActionName(sim->controller().action()));
    ImGui::Text("speed %.3f BL/s   heading %.1f deg", sim->speed_bl_per_s(),
                sim->yaw() * kRadToDeg);
    ImGui::TextWrapped("%s", v.message.c_str());
    ImGui::Separator();
    ImGui::Text("muscle activations");
    const char* names[3] = {"front", "middle", "back"};
    for (int seg = 0; seg < 3; ++seg)
      for (fish::sim::Side side : {fish::sim::Side::kLeft, fish::sim::Side::kRight}) {
        char label[32];
        std::snprintf(label, sizeof label, "%s %s", names[seg], fish::sim::SideName(side));
        ImGui::ProgressBar(static_cast<float>(s.activation.at(seg, side)), ImVec2(150, 0), label);
        if (side == fish::sim::Side::kLeft) ImGui::SameLine();
      }
    ImGui::Separator();
    float angle = static_cast<float>(v.turn_angle_deg);
    if (ImGui::SliderFloat("turn angle, deg", &angle, 15, 180, "%.0f")) v.turn_angle_deg = angle;
    float speed = static_cast<float>(v.speed_command);
    if (ImGui::SliderFloat("swim speed", &speed, 0, 1, "%.2f")) {
      v.speed_command = speed;
      fish::sim::ScheduleEntry e;
      e.action = fish::sim::Action::kSwim;
      e.speed = speed;
      sim->controller().Command(e, s.time);
    }
    if (ImGui::Button("turn left")) Key("left");
    ImGui::SameLine();
    if (ImGui::Button("turn right")) Key("right");
    ImGui::SameLine();
    if (ImGui::Button("glide")) {
      fish::sim::ScheduleEntry e;
      e.action = fish::sim::Action::kGlide;
      sim->controller().Command(e, s.time);
    }
    if (ImGui::CollapsingHeader("controller parameters")) {
      fish::sim::ControllerParams p = sim->controller().params();
      bool changed = false;
      auto edit = [&](const char* label, double* x, double lo, double hi, const char* fmt) {
        float f = static_cast<float>(*x);
        if (ImGui::SliderFloat(label, &f, static_cast<float>(lo), static_cast<float>(hi), fmt)) {
          *x = f;
          changed = true;
        }
      };
      edit("phase lag, deg", &p.phase_lag_deg, -180, 180, "%.0f");
      edit("slew, 1/s", &p.slew_per_s, 0.5, 100, "%.1f");
      edit("heading gain, 1/deg", &p.heading_gain_per_deg, 0, 1, "%.3f");
      edit("turn gain, 1/deg", &p.turn_gain_per_deg, 0.001, 1, "%.3f");
      edit("turn depth", &p.turn_depth, 0, 1, "%.2f");
      edit("turn frequency, Hz", &p.turn_frequency_hz, 0.1, 10, "%.2f");
      for (size_t i = 0; i < p.swim_map.size(); ++i) {
        char label[48];
        std::snprintf(label, sizeof label, "swim map, speed %.2f: Hz", p.swim_map[i].speed);
        edit(label, &p.swim_map[i].frequency_hz, 0.1, 10, "%.2f");
        std::snprintf(label, sizeof label, "swim map, speed %.2f: depth", p.swim_map[i].speed);
        edit(label, &p.swim_map[i].depth, 0, 1, "%.2f");
        if (std::isnan(p.swim_map[i].phase_lag_deg)) continue;  // the shared lag above
        std::snprintf(label, sizeof label, "swim map, speed %.2f: lag, deg", p.swim_map[i].speed);
        edit(label, &p.swim_map[i].phase_lag_deg, -360, 360, "%.0f");
      }
      if (changed) sim->controller().SetParams(p);
      char save_label[300];
      std::snprintf(save_label, sizeof save_label, "save as %s", save_path.c_str());
      if (ImGui::Button(save_label)) SaveYaml();
    }
    if (ImGui::CollapsingHeader("keys")) {
      ImGui::TextWrapped(
          "left/right: turn by the angle above   up/down: swim speed -/+ 0.1 (both steer fish "
          "0)   space: pause   .: one step   W wireframe   F fins   T texture   N nodes and "
          "units   C camera follows fish 0 (else orbits the school)   R reset   S save   Esc "
          "quit   mouse: drag to orbit, wheel to zoom");
    }
    ImGui::PopItemWidth();
    ImGui::End();
  }
};

Viewer* g_viewer = nullptr;

void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
  ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
  if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
  const char* name = nullptr;
  switch (key) {
    case GLFW_KEY_LEFT:
      name = "left";
      break;
    case GLFW_KEY_RIGHT:
      name = "right";
      break;
    case GLFW_KEY_UP:
      name = "up";
      break;
    case GLFW_KEY_DOWN:
      name = "down";
      break;
    case GLFW_KEY_SPACE:
      name = "space";
      break;
    case GLFW_KEY_PERIOD:
      name = ".";
      break;
    case GLFW_KEY_W:
      name = "w";
      break;
    case GLFW_KEY_F:
      name = "f";
      break;
    case GLFW_KEY_T:
      name = "t";
      break;
    case GLFW_KEY_N:
      name = "n";
      break;
    case GLFW_KEY_C:
      name = "c";
      break;
    case GLFW_KEY_R:
      name = "r";
      break;
    case GLFW_KEY_S:
      name = "s";
      break;
    case GLFW_KEY_ESCAPE:
      name = "escape";
      break;
    default:
      return;
  }
  g_viewer->Key(name);
}

void OnScroll(GLFWwindow* window, double dx, double dy) {
  ImGui_ImplGlfw_ScrollCallback(window, dx, dy);
  if (ImGui::GetIO().WantCaptureMouse) return;
  double& d = g_viewer->Distance();
  d = std::clamp(d * std::pow(0.9, dy), 0.2, 500.0);
}

int Run(ViewArgs& a) {
  auto sc = fish::config::LoadScenarioFile(a.scenario, a.sets);
  if (!sc.ok()) {
    std::cerr << sc.error().message << "\n";
    return kExitBadInput;
  }
  PrintScenarioWarnings(sc.value());
  if (!ResolveDisplayOptions(a.display, "view")) return kExitBadInput;
  // --keep-base: the file saved over, and a first try of it before the window opens.
  std::string base_file;
  if (a.keep_base) {
    auto b = fish::config::ScenarioBaseFile(a.scenario);
    auto over = b.ok() ? fish::config::ScenarioToYamlOverBase(sc.value(), b.value(), a.save)
                       : fish::sim::Result<std::string>(b.error());
    if (!over.ok()) {
      std::cerr << "fishsim view: --keep-base: " << over.error().message << "\n";
      return kExitBadInput;
    }
    base_file = b.value();
  }
  if (!a.screenshot.empty() && a.frames == 0) {
    std::cerr << "fishsim view: --screenshot needs --frames N (the frame to save is the last)\n";
    return kExitBadInput;
  }
  // Files are written into existing folders only: checked before the window opens.
  for (auto [path, option] :
       {std::pair{&a.screenshot, "--screenshot"}, std::pair{&a.save, "--save"}}) {
    const std::filesystem::path parent = std::filesystem::path(*path).parent_path();
    std::error_code ec;
    if (!path->empty() && !parent.empty() && !std::filesystem::is_directory(parent, ec)) {
      std::cerr << "fishsim view: " << option << " " << *path << ": the folder " << parent.string()
                << " does not exist\n";
      return kExitBadInput;
    }
  }
  // Keys given on the command line are checked before a window opens.
  std::vector<std::string> keys;
  {
    std::stringstream ss(a.keys);
    std::string k;
    const std::vector<std::string> known = {"left", "right", "up", "down", "space", ".", "w",
                                            "f",    "t",     "n",  "c",    "r",     "s"};
    while (std::getline(ss, k, ',')) {
      if (std::find(known.begin(), known.end(), k) == known.end()) {
        std::cerr << "fishsim view: --keys: unknown key '" << k
                  << "' (known: left right up down space . w f t n c r s)\n";
        return kExitBadInput;
      }
      keys.push_back(k);
    }
  }
  // The world is made before a window opens (a school that cannot be laid out is bad input).
  auto live = LiveSim::Create(sc.value());
  if (!live.ok()) {
    std::cerr << live.error().message << "\n";
    return kExitBadInput;
  }
  // GLFW's own report of a missing display is replaced by the one below.
  static bool initializing = true;
  glfwSetErrorCallback([](int code, const char* what) {
    if (!initializing) std::cerr << "fishsim view: GLFW error " << code << ": " << what << "\n";
  });
  const bool initialized = glfwInit() == GLFW_TRUE;
  initializing = false;
  if (!initialized) {
    std::cerr << "fishsim view: no display (set DISPLAY, or run it under xvfb-run; headless "
                 "pictures and videos: fishsim render)\n";
    return kExitBadInput;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // GLFW_SAMPLES 1 asks for a multisample buffer of one sample, which llvmpipe draws about 2.5x
  // slower than none: --samples 1 (the default) means none.
  glfwWindowHint(GLFW_SAMPLES, a.display.samples > 1 ? a.display.samples : 0);
  GLFWwindow* window = glfwCreateWindow(a.display.width, a.display.height,
                                        ("fishsim view " + a.scenario).c_str(), nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    std::cerr << "fishsim view: cannot open an OpenGL 3.3 core window\n";
    return kExitBadInput;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(a.frames > 0 ? 0 : 1);
  int status = kExitOk;
  {
    LiveSim& sim = live.value();
    auto painter = FishPainter::Create(sim, a.display);
    if (!painter) {
      glfwDestroyWindow(window);
      glfwTerminate();
      return kExitBadInput;
    }
    Viewer viewer;
    viewer.sim = &sim;
    viewer.painter = painter.get();
    viewer.save_path = a.save;
    viewer.save_over = base_file;
    viewer.v.turn_angle_deg = a.turn_angle_deg;
    // One fish: 1.6 body lengths (or --distance). Several: the orbit frames the school and
    // follow starts 1.6 from fish 0 (or both at --distance).
    const double aspect = static_cast<double>(a.display.width) / a.display.height;
    viewer.v.distance =
        CameraDistanceBl(sim, fish::render::ViewMode::kSide, a.display.distance_bl, aspect);
    viewer.v.follow_distance =
        CameraDistanceBl(sim, fish::render::ViewMode::kFollow, a.display.distance_bl, aspect);
    // The starting camera of --view: side from +z, top from above, front from +x, follow from
    // behind (then turning with the fish).
    viewer.v.follow = a.display.view_mode == fish::render::ViewMode::kFollow;
    if (a.display.view_mode == fish::render::ViewMode::kTop) viewer.v.elevation = 1.5;
    if (a.display.view_mode == fish::render::ViewMode::kFront)
      viewer.v.azimuth = 0.5 * std::numbers::pi;
    if (!sc.value().schedule.empty()) viewer.v.speed_command = sc.value().schedule.front().speed;
    g_viewer = &viewer;

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(window, false);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    glfwSetKeyCallback(window, OnKey);
    glfwSetScrollCallback(window, OnScroll);
    glfwSetCharCallback(window, ImGui_ImplGlfw_CharCallback);
    glfwSetMouseButtonCallback(window, ImGui_ImplGlfw_MouseButtonCallback);
    glfwSetWindowFocusCallback(window, ImGui_ImplGlfw_WindowFocusCallback);
    glfwSetCursorEnterCallback(window, ImGui_ImplGlfw_CursorEnterCallback);

    auto last = std::chrono::steady_clock::now();
    const auto start = last;
    int frames_drawn = 0;
    ViewClock clock;      // stepping, and drawing (the scene, the panel and the swap)
    double sim_debt = 0;  // simulated seconds owed to real time
    std::string failure;
    for (int frame = 0; !glfwWindowShouldClose(window) && !viewer.v.quit; ++frame) {
      glfwPollEvents();
      if (frame < static_cast<int>(keys.size())) viewer.Key(keys[static_cast<size_t>(frame)]);
      // Mouse orbit: drag with the left button outside the panel.
      double mx = 0, my = 0;
      glfwGetCursorPos(window, &mx, &my);
      const bool down = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS &&
                        !ImGui::GetIO().WantCaptureMouse;
      if (down && viewer.dragging) {
        viewer.v.azimuth -= 0.01 * (mx - viewer.last_x);
        viewer.v.elevation =
            std::clamp(viewer.v.elevation + 0.01 * (my - viewer.last_y), -1.5, 1.5);
      }
      viewer.dragging = down;
      viewer.last_x = mx;
      viewer.last_y = my;

      // Real time: step the fixed dt until the simulation catches up with the clock, at most
      // a tenth of a second per frame and, in real time, at most kMaxStepWallS of stepping
      // (slower machines, or many fish, then run slower than real time and stay responsive).
      // With --frames every frame steps 1/30 s, however long it takes.
      const auto now = std::chrono::steady_clock::now();
      const double wall = std::chrono::duration<double>(now - last).count();
      last = now;
      const auto step0 = std::chrono::steady_clock::now();
      if (failure.empty()) {
        if (!viewer.v.paused) {
          sim_debt = std::min(sim_debt + (a.frames > 0 ? 1.0 / 30 : wall), 0.1);
          while (sim_debt >= sim.params().dt && failure.empty()) {
            failure = sim.StepOnce();
            sim_debt -= sim.params().dt;
            if (a.frames == 0 && SecondsSince(step0) > kMaxStepWallS) break;
          }
        } else if (viewer.v.step_once) {
          failure = sim.StepOnce();
          viewer.v.step_once = false;
        }
        if (!failure.empty()) {
          viewer.v.message = "the simulation diverged at t = " + std::to_string(sim.state().time) +
                             " s: " + failure + " (R resets)";
          viewer.v.paused = true;
          std::cerr << "fishsim view: " << viewer.v.message << "\n";
          failure.clear();
        }
      }
      const auto step1 = std::chrono::steady_clock::now();
      clock.step_s += std::chrono::duration<double>(step1 - step0).count();
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(window, &fw, &fh);
      painter->Paint(sim, viewer.Camera(), std::max(fw, 1), std::max(fh, 1));
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      viewer.Panel();
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      const bool last_frame = a.frames > 0 && frame + 1 >= a.frames;
      if (last_frame && !a.screenshot.empty()) {
        std::vector<std::uint8_t> raw(static_cast<size_t>(fw) * static_cast<size_t>(fh) * 3);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, fw, fh, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
        const fish::render::Image im = fish::render::FromBottomUpRgb(raw, fw, fh);
        auto w = fish::render::WritePng(a.screenshot, im);
        if (!w.ok()) {
          std::cerr << "fishsim view: --screenshot " << w.error().message << "\n";
          status = kExitBadInput;
        }
      }
      glfwSwapBuffers(window);
      clock.draw_s +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - step1).count();
      ++frames_drawn;
      if (last_frame) break;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "view: t = " << sim.state().time << " s, speed " << sim.speed_bl_per_s()
              << " BL/s, heading " << sim.yaw() * kRadToDeg << " deg; " << frames_drawn
              << " frames in " << wall << " s (" << frames_drawn / std::max(wall, 1e-9)
              << " frames/s)";
    if (!viewer.v.message.empty()) std::cout << " (" << viewer.v.message << ")";
    std::cout << "\n";
    const double n = std::max(frames_drawn, 1);
    std::printf(
        "view: %d fish; per frame: stepping %.1f ms, drawing %.1f ms (%d fish drawn, %lld "
        "skin triangles in the last)\n",
        sim.size(), 1e3 * clock.step_s / n, 1e3 * clock.draw_s / n, painter->fish_drawn(),
        painter->triangles());
    std::fflush(stdout);
    if (viewer.save_failed) {
      std::cerr << "fishsim view: --save " << a.save << ": " << viewer.v.message << "\n";
      status = kExitBadInput;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    painter.reset();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace

void RegisterView(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("view", kViewDescription);
  auto a = std::make_shared<ViewArgs>();
  cmd->add_option("SCENARIO", a->scenario, "scenario file (.yaml)")->required();
  cmd->add_option("--set", a->sets, "override a scenario value, KEY.PATH=VALUE (as in run)")
      ->take_all();
  cmd->add_option("--save", a->save, "where the panel's save button writes the scenario (YAML)")
      ->capture_default_str();
  cmd->add_flag("--keep-base", a->keep_base,
                "save as base: (the scenario's own base, or the scenario file when it has none) "
                "and only what differs from it, instead of the whole scenario");
  cmd->add_option("--turn-angle", a->turn_angle_deg, "angle of a left/right key turn, degrees")
      ->check(CLI::Range(1.0, 360.0))
      ->capture_default_str();
  cmd->add_option("--frames", a->frames,
                  "stop after this many frames, each 1/30 s of simulated time (for scripted "
                  "runs and tests; 0 = until the window is closed)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--screenshot", a->screenshot, "with --frames: save the last frame as a PNG");
  cmd->add_option("--keys", a->keys,
                  "press these keys, one per frame from the first (comma-separated names: left "
                  "right up down space . w f t n c r s)");
  AddDisplayOptions(cmd, a->display);
  cmd->callback([a, exit_code] { *exit_code = Run(*a); });
}

}  // namespace fishsim
