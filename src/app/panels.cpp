#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <tuple>

namespace vibwalk::app {

namespace {

bool slider_double(const char* label, double* v, double lo, double hi, const char* f = "%.3f") {
  return ImGui::SliderScalar(label, ImGuiDataType_Double, v, &lo, &hi, f);
}

void copy(char* dst, size_t n, const std::string& s) {
  std::snprintf(dst, n, "%s", s.c_str());
}

const char* kSolverNames[] = {"Newton-Raphson", "velocity integration"};

void simulation_section(Session& s, const FrameInfo& frame) {
  SimSettings& st = s.sim_settings();
  const Simulation& sim = s.simulation();
  if (ImGui::Button(st.running ? "Pause" : "Play")) st.running = !st.running;
  ImGui::SameLine();
  if (ImGui::Button("Step")) {
    st.running = false;
    s.step_once();
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset")) s.reset();
  slider_double("speed (RTF)", &st.target_rtf, 0.01, 4.0, "%.2f");
  double h_ms = st.substep * 1e3;
  if (slider_double("substep [ms]", &h_ms, 0.1, 2.0, "%.2f")) st.substep = h_ms * 1e-3;
  const bool substep_done = ImGui::IsItemDeactivatedAfterEdit();
  int solver = st.solver ? 1 + int(*st.solver) : 0;
  const char* solvers[] = {"each muscle's own", kSolverNames[0], kSolverNames[1]};
  if (ImGui::Combo("solver", &solver, solvers, 3)) {
    st.solver = solver == 0 ? std::nullopt : std::optional<SolverKind>(SolverKind(solver - 1));
    s.apply_sim_settings();
  }
  if (ImGui::Checkbox("hold sacrum", &st.root_held)) s.apply_sim_settings();
  ImGui::SameLine();
  if (ImGui::Checkbox(s.reflex_scenario() ? "posture reflexes" : "posture PD", &st.posture_pd))
    s.apply_sim_settings();
  if (substep_done) s.apply_sim_settings();
  ImGui::Text("t = %.3f s   RTF %.2f   %.0f fps", sim.time(), s.measured_rtf(), frame.fps);
  if (s.clock().behind())
    ImGui::TextColored(ImVec4(1, 0.6f, 0.2f, 1), "falling behind (%.2f s dropped)",
                       s.clock().dropped());
  if (sim.stopped()) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%s", sim.stop_message().c_str());
}

void muscle_row(Session& s, int i) {
  ExcitationPanel& ex = s.excitations();
  ImGui::PushID(i);
  double v = ex.value(i);
  ImGui::SetNextItemWidth(150);
  if (slider_double(ex.name(i).c_str(), &v, 0.0, 1.0, "%.2f")) ex.set(i, v);
  ImGui::SameLine(230);
  const Muscle& m = s.model().muscles[size_t(i)];
  int sv = int(m.solver);
  ImGui::SetNextItemWidth(90);
  if (ImGui::Combo("##solver", &sv, "Newton\0velocity\0")) s.set_muscle_solver(i, SolverKind(sv));
  ImGui::PopID();
}

void muscles_section(Session& s) {
  ExcitationPanel& ex = s.excitations();
  if (s.reflex())
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "reflexes drive the muscles; sliders idle");
  bool link = ex.link();
  if (ImGui::Checkbox("link left and right", &link)) ex.set_link(link);
  ImGui::SameLine();
  if (ImGui::Button("zero all")) ex.zero_all();
  for (const char side : {'L', 'R'}) {
    ImGui::TextDisabled(side == 'L' ? "left" : "right");
    for (int i : ex.side(side)) muscle_row(s, i);
  }
  for (int i = 0; i < ex.size(); ++i)  // muscles of neither side
    if (ex.mirror(i) < 0 && ex.name(i).size() > 2 && ex.name(i)[ex.name(i).size() - 2] != '_')
      muscle_row(s, i);
}

void platform_section(Session& s, PanelUi& ui) {
  PlatformSettings& p = s.platform();
  bool apply = ImGui::Checkbox("on", &p.on);
  int w = int(p.waveform);
  if (ImGui::Combo("waveform", &w, "sine\0CSV file\0scenario's\0")) {
    p.waveform = Waveform(w);
    apply = true;
  }
  if (p.waveform == Waveform::sine) {
    slider_double("amplitude [mm]", &p.amplitude_mm, 0.0, 50.0, "%.1f");
    apply |= ImGui::IsItemDeactivatedAfterEdit();
    slider_double("frequency [Hz]", &p.frequency_hz, 0.0, 10.0, "%.2f");
    apply |= ImGui::IsItemDeactivatedAfterEdit();
    slider_double("phase [deg]", &p.phase_deg, -180.0, 180.0, "%.0f");
    apply |= ImGui::IsItemDeactivatedAfterEdit();
  } else if (p.waveform == Waveform::csv) {
    ImGui::InputText("time,z file", ui.csv_path, sizeof ui.csv_path);
    ImGui::SameLine();
    if (ImGui::Button("load")) {
      p.csv_path = ui.csv_path;
      apply = true;
    }
  }
  slider_double("roll [deg]", &p.roll_amplitude_deg, 0.0, 10.0, "%.1f");
  apply |= ImGui::IsItemDeactivatedAfterEdit();
  if (apply) s.apply_platform();
  ImGui::TextDisabled("changing the platform restarts at t = 0");
}

void model_section(Session& s, PanelUi& ui) {
  ImGui::TextWrapped("%s", s.status().c_str());
  ImGui::InputText("file", ui.open_path, sizeof ui.open_path);
  ImGui::SameLine();
  if (ImGui::Button("open")) s.open(ui.open_path);
  if (ImGui::Button("reload")) s.reload();
  ImGui::SameLine();
  ImGui::TextDisabled("(reloads by itself when the file changes)");
  if (ui.height <= 0) ui.height = s.model().subject.height;
  if (ui.mass <= 0) ui.mass = s.model().subject.mass;
  ImGui::InputDouble("height [m]", &ui.height, 0.01, 0.1, "%.3f");
  ImGui::InputDouble("mass [kg]", &ui.mass, 1.0, 5.0, "%.1f");
  if (ImGui::Button("rescale subject")) s.rescale(ui.height, ui.mass);
}

void record_section(Session& s, PanelUi& ui) {
  const ChannelRecorder& r = s.recorder();
  ImGui::InputText("folder", ui.record_dir, sizeof ui.record_dir);
  slider_double("rate [Hz]", &s.sim_settings().record_rate, 10.0, 1000.0, "%.0f");
  if (!r.recording()) {
    if (ImGui::Button("start recording") && s.start_recording(ui.record_dir))
      ui.message = std::string("recording into ") + ui.record_dir;
  } else {
    if (ImGui::Button("stop recording")) {
      const long rows = r.rows();
      if (s.stop_recording())
        ui.message = std::to_string(rows) + " rows written to " + ui.record_dir + "/channels.csv";
    }
    ImGui::SameLine();
    ImGui::Text("%ld rows", r.rows());
  }
  ImGui::InputText("PNG", ui.screenshot_path, sizeof ui.screenshot_path);
  ImGui::SameLine();
  if (ImGui::Button("screenshot")) ui.screenshot_requested = true;
}

void plot(const char* label, const RingBuffer& r, const char* unit) {
  float lo, hi;
  r.range(lo, hi);
  if (hi - lo < 1e-6f) {
    lo -= 0.5f * std::max(1e-3f, std::abs(lo) * 0.01f);
    hi += 0.5f * std::max(1e-3f, std::abs(hi) * 0.01f);
  }
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s %.4g %s", label, r.latest(), unit);
  ImGui::PlotLines("##plot", r.data(), r.size(), r.offset(), overlay, lo, hi,
                   ImVec2(ImGui::GetContentRegionAvail().x, 34));
}

void plots_window(Session& s, const PanelUi& ui, const FrameInfo& frame) {
  ImGui::SetNextWindowPos(
      ImVec2(float(frame.width) - ui.plots_width, float(frame.height) - ui.plots_height),
      ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(ui.plots_width, ui.plots_height), ImGuiCond_Always);
  ImGui::Begin("Plots", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
  const ExcitationPanel& ex = s.excitations();
  const PlotTraces& p = s.plots();
  if (ex.size() > 0 && s.plot_muscle < int(p.muscles.size())) {
    const std::string current = ex.name(s.plot_muscle);
    if (ImGui::BeginCombo("muscle", current.c_str())) {
      for (int i = 0; i < ex.size(); ++i)
        if (ImGui::Selectable(ex.name(i).c_str(), i == s.plot_muscle)) s.plot_muscle = i;
      ImGui::EndCombo();
    }
    const auto& m = p.muscles[size_t(s.plot_muscle)];
    int id = 0;
    for (auto [label, r, unit] :
         {std::tuple{"excitation", &m.excitation, ""}, std::tuple{"activation", &m.activation, ""},
          std::tuple{"force", &m.force, "N"}, std::tuple{"l_CE", &m.l_ce, "m"}}) {
      ImGui::PushID(id++);
      plot(label, *r, unit);
      ImGui::PopID();
    }
  }
  int id = 100;
  for (auto [label, r, unit] :
       {std::tuple{"platform z", &p.platform_z, "mm"}, std::tuple{"COM x", &p.com_x, "m"},
        std::tuple{"COM y", &p.com_y, "m"}, std::tuple{"COM z", &p.com_z, "m"}}) {
    ImGui::PushID(id++);
    plot(label, *r, unit);
    ImGui::PopID();
  }
  ImGui::End();
}

}  // namespace

void draw_panels(Session& s, PanelUi& ui, ViewState& view, const render::Scene& scene,
                 const FrameInfo& frame) {
  if (ui.open_path[0] == 0) copy(ui.open_path, sizeof ui.open_path, s.path());
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(ui.panel_width, float(frame.height)), ImGuiCond_Always);
  ImGui::Begin("vibwalk", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
  if (!s.errors().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", s.errors().c_str());
    ImGui::PopStyleColor();
  }
  if (!ui.message.empty()) ImGui::TextWrapped("%s", ui.message.c_str());
  if (s.has_model()) {
    if (ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen))
      simulation_section(s, frame);
    if (ImGui::CollapsingHeader("Muscles", ImGuiTreeNodeFlags_DefaultOpen)) muscles_section(s);
    if (ImGui::CollapsingHeader("Platform")) platform_section(s, ui);
    if (ImGui::CollapsingHeader("Model")) model_section(s, ui);
    if (ImGui::CollapsingHeader("Record")) record_section(s, ui);
  } else if (ImGui::CollapsingHeader("Model", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputText("file", ui.open_path, sizeof ui.open_path);
    if (ImGui::Button("open")) s.open(ui.open_path);
  }
  if (ImGui::CollapsingHeader("View")) draw_view_section(view, scene);
  ImGui::End();
  if (s.has_model()) plots_window(s, ui, frame);
}

}  // namespace vibwalk::app
