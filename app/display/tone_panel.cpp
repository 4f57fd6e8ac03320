#include "app/display/tone_panel.h"

#include <imgui.h>

#include <algorithm>

#include "app/display/choice_radios.h"

namespace tracelab::display {

void tone_controls(tracer::ToneMapping& tone) {
  ImGui::SliderFloat("exposure", &tone.exposure_stops, -4.0f, 4.0f, "%+.1f stops");
  ImGui::SliderFloat("gamma", &tone.gamma, 1.0f, 3.0f, "%.2f");
  // Ctrl+click types any value: keep it to what the CLI accepts.
  tone.exposure_stops =
      std::clamp(tone.exposure_stops, -tracer::kMaxExposureStops, tracer::kMaxExposureStops);
  tone.gamma = std::clamp(tone.gamma, tracer::kMinGamma, tracer::kMaxGamma);
  choice_radios("tone curve", tone.curve, tracer::tone_curves());
  if (ImGui::Button("as traced")) tone = tracer::ToneMapping{};
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("render --exposure %g --tonemap %s --gamma %g writes this PNG",
                      double(tone.exposure_stops),
                      tracer::name_of(tracer::tone_curves(), tone.curve), double(tone.gamma));
}

}  // namespace tracelab::display
