// Display benchmarks: skin tessellation (CPU) and headless frames at 1280 x 720 on Mesa's
// llvmpipe (EGL surfaceless): draw only, and draw + read back as the video path does.

#include <GL/glcorearb.h>
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include "fish/render/gl/egl_context.h"
#include "fish/render/gl/renderer.h"
#include "fish/render/skin_mesh.h"
#include "fish/render/texture.h"
#include "fish/sim/default_fish.h"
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
BENCHMARK_MAIN();
