#include "snapshot_model.hpp"

#include <filesystem>
#include <iostream>

#include "vibwalk/io/part_file.hpp"
#include "vibwalk/model/describe.hpp"
#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/render/camera.hpp"
#include "vibwalk/render/offscreen.hpp"
#include "vibwalk/render/scene_builder.hpp"

namespace vibwalk::cli {

int snapshot_model(const std::string& model_path, const std::string& out_dir) {
  Diagnostics diag;
  const auto model = load_model(model_path, diag);
  std::cerr << diag.format();
  if (!model) return 2;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << out_dir << ": error: cannot create the output folder: " << ec.message() << "\n";
    return 2;
  }
  const std::filesystem::path dir(out_dir);
  std::string error;
  if (!io::write_file_safely((dir / "model.json").string(), describe_json(*model), &error)) {
    std::cerr << error << "\n";
    return 1;
  }
  const auto pose = standing_pose(*model, zero_angles(*model));
  render::SceneState state;
  state.com_W = centre_of_mass(*model, pose);
  const auto scene = render::build_scene(*model, pose, state);
  auto renderer = render::OffscreenRenderer::create(1280, 720, 4, &error);
  if (!renderer) {
    std::cerr << "vibwalk-run: error: no off-screen GL context: " << error << "\n";
    return 2;
  }
  const std::pair<const char*, render::CameraPreset> views[] = {
      {"standing_front.png", render::CameraPreset::front},
      {"standing_side.png", render::CameraPreset::side}};
  for (const auto& [name, preset] : views) {
    const auto camera = render::framing_camera(preset, scene, 1280.0 / 720.0);
    if (!renderer->render_png(scene, camera, (dir / name).string(), {}, &error)) {
      std::cerr << error << "\n";  // names the file
      return 1;
    }
  }
  std::cout << "vibwalk-run: wrote " << (dir / "model.json").string() << ", "
            << (dir / "standing_front.png").string() << ", " << (dir / "standing_side.png").string()
            << "\n";
  return 0;
}

}  // namespace vibwalk::cli
