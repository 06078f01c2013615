// Display benchmarks: skin tessellation (CPU) and headless frames at 1280 x 720 on Mesa's
// llvmpipe (EGL surfaceless): draw only, and draw + read back as the video path does; and a
// school of 100 fish framed whole (docs/display.md "Many fish"), at the automatic level of detail
// or a fixed one, each frame tessellating every fish and drawing it.

#include <GL/glcorearb.h>
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include "fish/render/gl/egl_context.h"
#include "fish/render/gl/renderer.h"
#include "fish/render/skin_lod.h"
#include "fish/render/skin_mesh.h"
#include "fish/render/texture.h"
#include "fish/sim/default_fish.h"
#include "fish/sim/metrics.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"

namespace {

using namespace fish;

struct Scene {
  sim::FishModel model = sim::BuildModel(sim::DefaultFishDef()).value();
  sim::FishState state = sim::RestState(model);
  sim::NodeMatrix rest;
  std::unique_ptr<render::SkinTessellator> tess;
  render::SkinMesh mesh;

  Scene() {
    rest = state.positions;
    tess = std::make_unique<render::SkinTessellator>(render::BuildSkinLayout(model).value(), rest);
    sim::Workspace ws(model);
    sim::StepParams params;
    sim::SineDrive drive;
    drive.depth = 1;
    while (state.time < 2.0)
      sim::Step(model, params, sim::SineDriveCommand(drive, state.time), state, ws);
    tess->Update(state.positions, &mesh);
  }
};

void BM_Tessellate(benchmark::State& bench) {
  Scene s;
  for (auto _ : bench) {
    s.tess->Update(s.state.positions, &s.mesh);
    benchmark::DoNotOptimize(s.mesh.positions.data());
  }
}

// mode 0: draw + glFinish; 1: draw + read RGB; 2: draw + read BGRA.
void BM_Frame(benchmark::State& bench) {
  const int width = static_cast<int>(bench.range(0)), height = static_cast<int>(bench.range(1));
  const int samples = static_cast<int>(bench.range(2));
  const int mode = static_cast<int>(bench.range(3));
  auto context = render::gl::EglContext::Create();
  if (!context.ok()) {
    bench.SkipWithError(context.error().message.c_str());
    return;
  }
  Scene s;
  auto renderer = render::gl::Renderer::Create(render::GenerateFishTexture(s.mesh)).value();
  auto target = render::gl::OffscreenTarget::Create(width, height, samples).value();
  render::gl::Frame f;
  f.fish.push_back({&s.model, &s.state, &s.mesh, nullptr});
  f.floor_y = -10;
  const render::Camera cam =
      render::ViewCamera(render::ViewMode::kSide, sim::Vec3(-13, 0, 0), 0, s.model.body_length);
  std::vector<std::uint8_t> pixels;
  for (auto _ : bench) {
    s.tess->Update(s.state.positions, &s.mesh);
    target->Bind();
    renderer->Draw(f, cam, render::gl::DrawOptions{}, width, height);
    if (mode == 0) glFinish();
    if (mode == 1) target->ReadRgbBottomUp(&pixels);
    if (mode == 2) target->ReadBgraBottomUp(&pixels);
  }
  bench.counters["fps"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

// A school: n copies of the scene's swimming fish on a square grid one body length apart in x
// and z (as config/scenarios/lighthill_school.yaml's 100 fish in 10 x 10 body lengths), heights spread
// over 2 body lengths, each turned by its own heading so that the skins differ.
std::vector<sim::FishState> School(const Scene& s, int n) {
  std::vector<sim::FishState> fish;
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  const double L = s.model.body_length;
  for (int i = 0; i < n; ++i) {
    sim::FishState f = s.state;
    const double yaw = 0.3 * std::sin(1.7 * i);
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const sim::Vec3 offset(L * (i % side), L * std::sin(2.3 * i), L * (i / side));
    for (Eigen::Index k = 0; k < f.positions.rows(); ++k)
      f.positions.row(k) = (turn * f.positions.row(k).transpose() + offset).transpose();
    fish.push_back(std::move(f));
  }
  return fish;
}

// args: fish, tessellation (0 = automatic), read back (0: glFinish, 1: RGB as the video does).
void BM_School(benchmark::State& bench) {
  const int n = static_cast<int>(bench.range(0)), fixed = static_cast<int>(bench.range(1));
  const int width = 1280, height = 720;
  auto context = render::gl::EglContext::Create();
  if (!context.ok()) {
    bench.SkipWithError(context.error().message.c_str());
    return;
  }
  Scene s;
  const std::vector<sim::FishState> fish = School(s, n);
  const render::SkinLayout layout = render::BuildSkinLayout(s.model).value();
  std::map<int, render::SkinTessellator> by_steps;
  std::vector<render::SkinMesh> meshes(fish.size());
  auto renderer = render::gl::Renderer::Create(render::GenerateFishTexture(s.mesh)).value();
  auto target = render::gl::OffscreenTarget::Create(width, height, 1).value();
  // The whole school framed from the side, as fishsim render frames it.
  sim::Vec3 center = sim::Vec3::Zero();
  for (const auto& f : fish) center += sim::CenterOfMass(s.model, f);
  center /= n;
  double radius = 0;
  for (const auto& f : fish)
    for (Eigen::Index k = 0; k < f.positions.rows(); ++k)
      radius = std::max(radius, (f.positions.row(k).transpose() - center).norm());
  const double d = render::FitDistance(radius + 0.1 * s.model.body_length, 16.0 / 9);
  const render::Camera cam = render::ViewCamera(render::ViewMode::kSide, center, 0,
                                                s.model.body_length, d / s.model.body_length);
  render::gl::Frame frame;
  frame.floor_y = center.y() - radius;
  std::vector<double> length_px(fish.size());
  std::vector<int> steps;
  std::vector<std::uint8_t> pixels;
  long long triangles = 0;
  for (auto _ : bench) {
    for (size_t i = 0; i < fish.size(); ++i)
      length_px[i] = render::ProjectedSizePx(cam, height, sim::CenterOfMass(s.model, fish[i]),
                                             s.model.body_length);
    render::ChooseTessellation(length_px, fixed, &steps);
    frame.fish.clear();
    triangles = 0;
    for (size_t i = 0; i < fish.size(); ++i) {
      auto it = by_steps.find(steps[i]);
      if (it == by_steps.end())
        it = by_steps.emplace(steps[i], render::SkinTessellator(layout, s.rest, steps[i], steps[i]))
                 .first;
      it->second.Update(fish[i].positions, &meshes[i]);
      frame.fish.push_back({&s.model, &fish[i], &meshes[i], nullptr});
      triangles += render::SkinTriangles(steps[i]);
    }
    target->Bind();
    renderer->Draw(frame, cam, render::gl::DrawOptions{}, width, height);
    if (bench.range(2) == 0) glFinish();
    if (bench.range(2) == 1) target->ReadRgbBottomUp(&pixels);
  }
  bench.counters["fps"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.counters["triangles"] = static_cast<double>(triangles);
}

}  // namespace

BENCHMARK(BM_Tessellate);
BENCHMARK(BM_Frame)
    ->ArgNames({"w", "h", "samples", "read"})
    ->Args({1280, 720, 1, 0})
    ->Args({1280, 720, 4, 0})
    ->Args({1280, 720, 1, 1})
    ->Args({1280, 720, 1, 2})
    ->Args({1280, 720, 4, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_School)
    ->ArgNames({"fish", "tess", "read"})
    ->Args({100, 0, 0})
    ->Args({100, 0, 1})
    ->Args({100, 3, 0})
    ->Args({100, 4, 0})
    ->Args({100, 6, 0})
    ->Args({100, 10, 0})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
