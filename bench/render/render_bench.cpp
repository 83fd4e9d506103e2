// Milliseconds per off-screen (OSMesa, llvmpipe) frame of the default model at 1280 x 720.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/render/offscreen.hpp"
#include "vibwalk/render/overlay.hpp"
#include "vibwalk/render/scene_builder.hpp"

namespace {

using namespace vibwalk;

const Model& default_model() {
  static const Model model = [] {
    Diagnostics diag;
    auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
    if (!m) {
      std::fprintf(stderr, "%s\n", diag.format().c_str());
      std::abort();
    }
    return *m;
  }();
  return model;
}

render::Scene default_scene() {
  const Model& m = default_model();
  const auto pose = standing_pose(m, zero_angles(m));
  render::SceneState st;
  for (std::size_t i = 0; i < m.muscles.size(); ++i) st.activations.push_back(0.5);
  st.com_W = centre_of_mass(m, pose);
  st.grf = {{Eigen::Vector3d(0.05, 0, -0.1), Eigen::Vector3d(0, 358, 0)},
            {Eigen::Vector3d(0.05, 0, 0.1), Eigen::Vector3d(0, 358, 0)}};
  return render::build_scene(m, pose, st);
}

void BM_OffscreenFrame(benchmark::State& state) {
  const int samples = int(state.range(0));
  std::string error;
  auto r = render::OffscreenRenderer::create(1280, 720, samples, &error);
  if (!r) {
    state.SkipWithError(error.c_str());
    return;
  }
  const render::Scene scene = default_scene();
  const render::Camera cam =
      render::framing_camera(render::CameraPreset::front, scene, 1280.0 / 720);
  for (auto _ : state) benchmark::DoNotOptimize(r->render(scene, cam).rgba.data());
  state.SetLabel(r->description());
}
BENCHMARK(BM_OffscreenFrame)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildScene(benchmark::State& state) {
  const Model& m = default_model();
  const auto pose = standing_pose(m, zero_angles(m));
  for (auto _ : state) benchmark::DoNotOptimize(render::build_scene(m, pose).capsules.data());
}
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMicrosecond);

void BM_WritePng(benchmark::State& state) {
  std::string error;
  auto r = render::OffscreenRenderer::create(1280, 720, 0, &error);
  if (!r) {
    state.SkipWithError(error.c_str());
    return;
  }
  const render::Scene scene = default_scene();
  const render::Image img =
      r->render(scene, render::framing_camera(render::CameraPreset::front, scene, 1280.0 / 720));
  const std::string path =
      (std::filesystem::temp_directory_path() / "vibwalk_render_bench.png").string();
  for (auto _ : state) benchmark::DoNotOptimize(render::write_png(path, img));
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FrameStamp(benchmark::State& state) {
  render::Image img;
  img.width = 1280;
  img.height = 720;
  img.rgba.assign(std::size_t(1280) * 720 * 4, 128);
  render::FrameStamp s;
  s.time = 12.345;
  s.platform_z = -0.0049;
  s.bar_range = 0.005;
  for (auto _ : state) {
    render::draw_frame_stamp(img, s);
    benchmark::DoNotOptimize(img.rgba.data());
  }
}
BENCHMARK(BM_FrameStamp)->Unit(benchmark::kMicrosecond);

// One video frame as vibwalk-run makes it: render (4x multisampling) and read back, stamp,
// encode and write the PNG.
void BM_VideoFrame(benchmark::State& state) {
  std::string error;
  auto r = render::OffscreenRenderer::create(1280, 720, 4, &error);
  if (!r) {
    state.SkipWithError(error.c_str());
    return;
  }
  const render::Scene scene = default_scene();
  const render::Camera cam =
      render::framing_camera(render::CameraPreset::front, scene, 1280.0 / 720);
  const std::string path =
      (std::filesystem::temp_directory_path() / "vibwalk_render_bench_frame.png").string();
  render::FrameStamp s;
  s.bar_range = 0.005;
  for (auto _ : state) {
    render::Image img = r->render(scene, cam);
    s.time += 1.0 / 30;
    render::draw_frame_stamp(img, s);
    benchmark::DoNotOptimize(render::write_png(path, img));
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_VideoFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
