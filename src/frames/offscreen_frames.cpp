#include "vibwalk/frames/offscreen_frames.hpp"

#include "vibwalk/render/scene_builder.hpp"

namespace vibwalk::frames {

render::Scene frame_scene(const runner::FrameContext& frame) {
  std::vector<SegmentPose> poses;
  poses.reserve(frame.state.segments.size());
  for (const SegmentState& s : frame.state.segments) poses.push_back(s.pose);
  render::SceneState st;
  for (const MuscleRecord& m : frame.muscles) {
    st.muscle_paths_W.push_back(m.path_W);
    st.activations.push_back(m.update.activation);
    st.forces.push_back(m.update.f_se);
  }
  st.com_W = frame.state.com_W;
  for (const FootContact& f : frame.state.feet)
    if (f.points > 0) st.grf.push_back({f.cop_W, f.force_W});
  st.platform_offset_W = Eigen::Vector3d(0, 0, frame.state.platform.z);
  return render::build_scene(frame.model, poses, st);
}

bool OffscreenFrames::ensure_context(std::string* error) {
  if (renderer_) return true;
  std::string why;
  renderer_ = render::OffscreenRenderer::create(width_, height_, 4, &why);
  if (!renderer_ && error) *error = "no off-screen GL context: " + why;
  return renderer_ != nullptr;
}

bool OffscreenFrames::snapshot(const runner::FrameContext& frame, const std::string& png_path,
                               std::string* error) {
  if (!ensure_context(error)) return false;
  const render::Scene scene = frame_scene(frame);
  const auto camera = render::framing_camera(render::CameraPreset::front, scene,
                                             static_cast<double>(width_) / height_);
  return renderer_->render_png(scene, camera, png_path, {}, error);
}

bool OffscreenFrames::begin_video(const std::string& frames_dir, double fps, std::string* error) {
  if (!ensure_context(error)) return false;
  writer_ = std::make_unique<render::FrameSequenceWriter>(frames_dir, fps);
  video_camera_.reset();
  return true;
}

bool OffscreenFrames::video_frame(const runner::FrameContext& frame, std::string* error) {
  if (!writer_ || !ensure_context(error)) return false;
  const render::Scene scene = frame_scene(frame);
  // One camera for the whole video, framed on the first frame, so the view does not swim.
  if (!video_camera_)
    video_camera_ = render::framing_camera(render::CameraPreset::front, scene,
                                           static_cast<double>(width_) / height_);
  return writer_->add(renderer_->render(scene, *video_camera_), error);
}

std::string OffscreenFrames::end_video(const std::string& mp4_path, bool* written) {
  *written = false;
  if (!writer_) return "no frames";
  const render::VideoResult v = writer_->encode_mp4(mp4_path);
  *written = v.written;
  return std::to_string(writer_->frame_count()) + " frames; " + v.message;
}

}  // namespace vibwalk::frames
