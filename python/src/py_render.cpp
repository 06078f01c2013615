// fishsim.render: a picture of a scenario at a simulated time, as `fishsim render --png` draws it
// (headless, Mesa's EGL surfaceless platform), returned as a numpy array and optionally written
// as a PNG (docs/python.md).

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "fish/render/gl/egl_context.h"
#include "fish/render/gl/renderer.h"
#include "fish/render/image.h"
#include "fishsim/fish_painter.h"
#include "fishsim/live_sim.h"
#include "py_common.h"

namespace fishsim_py {
namespace {

// Width x height x channels uint8, rows from the top of the picture.
py::array_t<std::uint8_t> ToArray(const fish::render::Image& image) {
  py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(image.height),
                               static_cast<py::ssize_t>(image.width),
                               static_cast<py::ssize_t>(image.channels)});
  std::memcpy(a.mutable_data(), image.pixels.data(), image.pixels.size());
  return a;
}

// What Draw produced: the picture, or why there is none.
struct Drawn {
  fish::render::Image image;
  std::string diverged;     // the step failure, "" if the run reached the time
  std::string setup_error;  // what could not be set up, ""
};

// As fishsim render --png: the context, the painter (which places the floor under the fish as
// they start) and the multisampled target, then the run to time t and the picture.
Drawn Draw(fishsim::LiveSim& sim, const fishsim::DisplayOptions& options, double t) {
  Drawn d;
  auto context = fish::render::gl::EglContext::Create();
  if (!context.ok()) return {{}, "", context.error().message};
  std::unique_ptr<fishsim::FishPainter> painter = fishsim::FishPainter::Create(sim, options);
  if (!painter) return {{}, "", "the fish's skin could not be prepared"};
  auto target = fish::render::gl::OffscreenTarget::Create(options.width, options.height, 4);
  if (!target.ok()) return {{}, "", target.error().message};
  d.diverged = sim.AdvanceTo(t);
  if (!d.diverged.empty()) return d;
  target.value()->Bind();
  painter->Paint(sim, painter->ViewCamera(sim), options.width, options.height);
  d.image = target.value()->ReadImage();
  return d;
}

py::array_t<std::uint8_t> Render(const py::object& scenario, const py::object& overrides,
                                 std::optional<double> time, std::pair<int, int> size,
                                 const std::string& view, const py::object& png) {
  const fish::config::ScenarioDef sc = LoadScenario(scenario, overrides);
  const double duration = sc.simulation.duration_s;
  const double t = time.value_or(duration);
  if (!(t >= 0) || t > duration)
    RaiseConfigError("render: time " + std::to_string(t) + " s is outside the scenario [0, " +
                     std::to_string(duration) + "] s");
  const auto [width, height] = size;
  if (width < fishsim::kMinPictureSide || height < fishsim::kMinPictureSide ||
      width > fishsim::kMaxPictureSide || height > fishsim::kMaxPictureSide)
    RaiseConfigError("render: size (" + std::to_string(width) + ", " + std::to_string(height) +
                     ") must be within 16-8192 pixels each way");
  const std::optional<fish::render::ViewMode> mode = fish::render::ParseViewMode(view);
  if (!mode) RaiseConfigError("render: view '" + view + "' must be side, top, front or follow");
  std::optional<std::string> png_path;
  if (!png.is_none()) png_path = PathText(png);

  auto live = fishsim::LiveSim::Create(sc);
  if (!live.ok()) RaiseConfigError(live.error().message);
  fishsim::LiveSim& sim = live.value();
  fishsim::DisplayOptions options;
  options.width = width;
  options.height = height;
  options.view_mode = *mode;
  Drawn d;
  {
    py::gil_scoped_release release;
    d = Draw(sim, options, t);
  }
  if (!d.diverged.empty())
    RaiseSimulationError("the simulation diverged at t = " + std::to_string(sim.state().time) +
                         " s: " + d.diverged);
  if (!d.setup_error.empty()) throw std::runtime_error("render: " + d.setup_error);
  const fish::render::Image& image = d.image;
  if (png_path) {
    auto w = fish::render::WritePng(*png_path, image);
    if (!w.ok()) RaiseConfigError("render: png " + w.error().message);
  }
  return ToArray(image);
}

}  // namespace

void BindRender(py::module_& m) {
  m.def("render", &Render, py::arg("scenario"), py::arg("overrides") = py::none(),
        py::arg("time") = py::none(), py::arg("size") = std::pair<int, int>{640, 360},
        py::arg("view") = "side", py::arg("png") = py::none(),
        "Draws the scenario at simulated time `time` (s; default its end) as `fishsim render "
        "--png` does, headless: `size` (width, height) pixels, `view` side, top, front or "
        "follow, the default skin texture, fins and floor, 4x multisampling. Returns the picture "
        "as a (height, width, 3) uint8 numpy array, top row first; with png=PATH also writes it "
        "as a PNG (through a temporary file and a rename). Raises ConfigError for bad input and "
        "SimulationError if the run diverges before `time`.");
}

}  // namespace fishsim_py
