// Probe text and the render view's cached surface pick.
#include "data_probe.h"

#include <cstdio>

#include "core/render/picking.h"
#include "ui/session/volume_facts.h"

namespace vs::ui {

std::string probe_text(const Volume& v, const ProbeSample& s) {
    if (!s.inside) return "outside the data";
    const char* unit = volume_facts(v).units == ValueUnits::hounsfield ? " HU" : "";
    char text[200];
    std::snprintf(text, sizeof text, "%g%s  voxel (%d, %d, %d)  world (%.1f, %.1f, %.1f) mm", double(s.value), unit,
                  s.voxel.x, s.voxel.y, s.voxel.z, s.world.x, s.world.y, s.world.z);
    return text;
}

std::optional<ProbeSample> render_probe(const Scene& scene, const VolumePtr& data, glm::dvec2 at,
                                        std::uint64_t version) {
    static glm::dvec2 last_at{-1e9};
    static std::uint64_t last_version = ~std::uint64_t(0), last_volume = 0;
    static std::optional<ProbeSample> last;
    const std::uint64_t volume = data->id();
    if (at == last_at && version == last_version && volume == last_volume) return last;
    last_at = at;
    last_version = version;
    last_volume = volume;
    last.reset();
    try {
        if (const auto p = pick_surface(scene, data, at.x, at.y)) last = probe_voxel(*data, *p);
    } catch (const std::exception&) {
        // An invalid scene mid-edit: no probe this frame; the render view says what is wrong.
    }
    return last;
}

void draw_probe_label(ImDrawList* draw, ImVec2 min, ImVec2 max, const std::string& text) {
    const float h = ImGui::GetTextLineHeight() + 4.0f;
    draw->AddRectFilled(min, ImVec2(max.x, min.y + h), IM_COL32(0, 0, 0, 150));
    draw->AddText(ImVec2(min.x + 4.0f, min.y + 2.0f), IM_COL32(240, 240, 200, 255), text.c_str());
}

}  // namespace vs::ui
