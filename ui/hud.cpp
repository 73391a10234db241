// The HUD line: the worker's last render statistics and ImGui's running frame-rate average.
#include "hud.h"

#include <imgui.h>

namespace vs::ui {

void hud_line(const RenderStatus& st) {
    if (!st.render_error.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", st.render_error.c_str());
        return;
    }
    const ImGuiIO& io = ImGui::GetIO();
    const float ui_ms = io.Framerate > 0.0f ? 1000.0f / io.Framerate : 0.0f;
    if (!st.has_stats) {
        ImGui::TextDisabled("rendering the first frame...   UI %.0f fps", io.Framerate);
        return;
    }
    const RenderStats& s = st.stats;
    // The paper's three cases: sampled fresh, re-composited from the cache, or an overlay.
    const char* path = s.path == RenderPath::recomposite ? "cache (re-composite)"
                       : s.path == RenderPath::unchanged ? "cache (unchanged)"
                                                         : to_string(s.path);
    const double mb = double(st.cache_completed ? st.completed_bytes : s.cache_bytes) / (1024.0 * 1024.0);
    ImGui::TextDisabled("%s %.0f ms  cache %.0f MB%s   UI %.0f fps (%.1f ms)", path, s.ms, mb,
                        s.cache_stride == 4 ? " (over budget)" : st.cache_completed ? " (complete)" : "",
                        io.Framerate, ui_ms);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Last render: its path (fresh samples, cache re-composite or overlay), its time and the "
                          "sample cache's size; \"complete\": while you looked, the rest of the view was sampled "
                          "too, so edits that reveal hidden material re-composite.\nUI: the explorer's own frame "
                          "rate and frame time.");
    if (st.link.remote) {
        ImGui::SameLine();
        ImGui::TextDisabled("  server %s: round trip %.0f ms (rendering %.0f ms)", st.link.server.c_str(),
                            st.link.round_trip_ms, st.link.server_ms);
        if (ImGui::IsItemHovered()) {
            const LinkStages& g = st.link.stages;
            ImGui::SetTooltip("The last render over the network, stage by stage:\n"
                              "server %.1f ms: hand-out %.1f ms, ranks' render %.1f ms (%d rank%s), compositing %.1f ms\n"
                              "encoding %.1f ms, sending %.1f ms (the server's)\n"
                              "transfer %.1f ms, decoding %.1f ms, painting %.1f ms (here)\n"
                              "display %.1f ms (texture uploads); %.0f KB in %d rectangle%s",
                              g.server_ms, g.handout_ms, g.render_ms, g.ranks, g.ranks == 1 ? "" : "s", g.compositing_ms, g.encoding_ms,
                              g.sending_ms, g.transfer_ms, g.decoding_ms, g.painting_ms, st.display_ms,
                              double(g.payload_bytes) / 1024.0, g.patches, g.patches == 1 ? "" : "s");
        }
    }
}

}  // namespace vs::ui
