// The HUD: the worker's last render statistics, ImGui's running frame-rate average and, when
// connected, the server's round trip, laid out in the width and lines the render view leaves.
#include "hud.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

namespace vs::ui {
namespace {

// One part of the HUD in its full words and in a shorter form for narrow panes.
struct HudPart {
    std::string full, brief;
};

template <typename... Args>
std::string format(const char* pattern, Args... args) {
    char text[256];
    std::snprintf(text, sizeof text, pattern, args...);
    return text;
}

std::vector<HudPart> hud_parts(const RenderStatus& st) {
    const ImGuiIO& io = ImGui::GetIO();
    const float ui_ms = io.Framerate > 0.0f ? 1000.0f / io.Framerate : 0.0f;
    std::vector<HudPart> parts;
    if (!st.has_stats) {
        parts.push_back({"rendering the first frame...", "rendering..."});
    } else {
        const RenderStats& s = st.stats;
        // The paper's three cases: sampled fresh, re-composited from the cache, or an overlay.
        const char* path = s.path == RenderPath::recomposite ? "cache (re-composite)"
                           : s.path == RenderPath::unchanged ? "cache (unchanged)"
                                                             : to_string(s.path);
        const double mb = double(st.cache_completed ? st.completed_bytes : s.cache_bytes) / (1024.0 * 1024.0);
        const char* note = s.cache_stride == 4 ? " (over budget)" : st.cache_completed ? " (complete)" : "";
        parts.push_back({format("%s %.0f ms  cache %.0f MB%s", path, s.ms, mb, note),
                         format("%s %.0f ms", to_string(s.path), s.ms)});
    }
    parts.push_back({format("UI %.0f fps (%.1f ms)", io.Framerate, ui_ms), format("UI %.0f ms", ui_ms)});
    if (st.link.remote)
        parts.push_back({format("server %s: round trip %.0f ms (rendering %.0f ms)", st.link.server.c_str(),
                                st.link.round_trip_ms, st.link.server_ms),
                         format("round trip %.0f ms", st.link.round_trip_ms)});
    return parts;
}

constexpr const char* kGap = "   ";

// The parts placed on lines of at most `width` pixels, in order; each line joins its parts with
// a wide gap. A part wider than the width takes a line of its own (and is clipped there).
std::vector<std::string> lay_out(const std::vector<std::string>& parts, float width) {
    std::vector<std::string> lines;
    for (const std::string& part : parts) {
        if (!lines.empty() && ImGui::CalcTextSize((lines.back() + kGap + part).c_str()).x <= width)
            lines.back() += kGap + part;
        else
            lines.push_back(part);
    }
    return lines;
}

// The fullest words that fit in `max_lines`: all in full, else the parts shortened from the
// last (the server's, when connected) back to the first; if even all shortened do not fit,
// the last line holds the rest.
std::vector<std::string> fitted_lines(const std::vector<HudPart>& parts, float width, int max_lines) {
    std::vector<std::string> lines;
    for (std::size_t full = parts.size() + 1; full-- > 0;) {  // the first `full` parts in full
        std::vector<std::string> words;
        for (std::size_t i = 0; i < parts.size(); ++i) words.push_back(i < full ? parts[i].full : parts[i].brief);
        lines = lay_out(words, width);
        if (int(lines.size()) <= max_lines) return lines;
    }
    // The rest joins the last line, to be clipped at the pane's edge rather than left out.
    const std::size_t last = std::size_t(max_lines) - 1;
    for (std::size_t i = last + 1; i < lines.size(); ++i) lines[last] += kGap + lines[i];
    lines.resize(last + 1);
    return lines;
}

}  // namespace

void hud_line(const RenderStatus& st, int max_lines) {
    if (!st.render_error.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", st.render_error.c_str());
        return;
    }
    const std::vector<HudPart> parts = hud_parts(st);
    ImGui::BeginGroup();
    for (const std::string& line : fitted_lines(parts, ImGui::GetContentRegionAvail().x, std::max(max_lines, 1)))
        ImGui::TextDisabled("%s", line.c_str());
    ImGui::EndGroup();
    if (!ImGui::IsItemHovered()) return;
    std::string all;
    for (const HudPart& p : parts) all += p.full + "\n";
    all += "Last render: its path (fresh samples, cache re-composite or overlay), its time and the sample cache's "
           "size; \"complete\": while you looked, the rest of the view was sampled too, so edits that reveal hidden "
           "material re-composite.\nUI: the explorer's own frame rate and frame time.";
    if (st.link.remote) {
        all += "\nServer: the round trip of the last render, from the edit to its last pixels here, and the server's "
               "own render time.";
        const LinkStages& g = st.link.stages;
        char stages[768];
        std::snprintf(stages, sizeof stages,
                      "\nThe last render over the network, stage by stage:\n"
                      "server %.1f ms: hand-out %.1f ms, ranks' render %.1f ms (%d rank%s), compositing %.1f ms\n"
                      "encoding %.1f ms, sending %.1f ms (the server's)\n"
                      "transfer %.1f ms, decoding %.1f ms, painting %.1f ms (here)\n"
                      "display %.1f ms (texture uploads); %.0f KB in %d rectangle%s",
                      g.server_ms, g.handout_ms, g.render_ms, g.ranks, g.ranks == 1 ? "" : "s", g.compositing_ms,
                      g.encoding_ms, g.sending_ms, g.transfer_ms, g.decoding_ms, g.painting_ms, st.display_ms,
                      double(g.payload_bytes) / 1024.0, g.patches, g.patches == 1 ? "" : "s");
        all += stages;
    }
    // ImGui's own place, under the mouse: off the image, so a screenshot with the pointer resting
    // on the HUD still shows the whole picture.
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(36.0f * ImGui::GetFontSize());
    ImGui::TextUnformatted(all.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

}  // namespace vs::ui
