// The window and frame loop around the Explorer, plus the headless replay/screenshot/state modes.
#include "app.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "core/util/image_io.h"
#include "ui/frame_times.h"
#include "ui/gl.h"
#include "ui/replay.h"

namespace vs::ui {
namespace {

using Clock = std::chrono::steady_clock;

struct WindowInput {
    std::vector<std::string> drops;
};

void on_drop(GLFWwindow* window, int count, const char** paths) {
    auto* input = static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) input->drops.emplace_back(paths[i]);
}

void on_glfw_error(int code, const char* text) { std::fprintf(stderr, "vseeds: GLFW error %d: %s\n", code, text); }

// DejaVu Sans where the system has it (fonts-dejavu-core), ImGui's own font otherwise, both
// scaled with the monitor's content scale; widget sizes follow.
void set_up_style(float scale) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is computed, there is nothing to remember
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.FrameRounding = 2.0f;
    style.ScaleAllSizes(scale);
    if (std::filesystem::exists(VSEEDS_FONT_PATH) && io.Fonts->AddFontFromFileTTF(VSEEDS_FONT_PATH, 15.0f * scale))
        return;
    ImFontConfig config;
    config.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&config);
}

// The default framebuffer as a PNG (or any write_image format), rows flipped to top-first.
void write_screenshot(const std::string& path, GLFWwindow* window) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    std::vector<unsigned char> bytes(std::size_t(w) * h * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned char* p = &bytes[(std::size_t(h - 1 - y) * w + x) * 3];
            image.at(x, y) = glm::vec3(p[0], p[1], p[2]) / 255.0f;
        }
    write_image(image, path);
}

void write_state(const std::string& path, const Explorer& explorer, const FrameTimes& times) {
    nlohmann::json j = explorer.state_json();
    j["frame_times"] = times.summary();
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        out << j.dump(2) << '\n';
        if (!out) throw std::runtime_error("cannot write " + path);
    }
    std::filesystem::rename(tmp, path);
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Whether this frame carries input: pointer motion, wheel, a button or a drag held, typing.
bool has_input(const ImGuiIO& io) {
    return io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f || io.MouseWheel != 0.0f ||
           io.MouseWheelH != 0.0f || ImGui::IsAnyMouseDown() || ImGui::IsAnyItemActive() ||
           !io.InputQueueCharacters.empty();
}

}  // namespace

int run_app(const AppOptions& options) {
    std::optional<Replay> replay;
    try {
        if (!options.replay.empty()) replay.emplace(options.replay);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "vseeds: %s\n", e.what());
        return 1;
    }
    const bool headless = replay || !options.screenshot.empty();

    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) return std::fprintf(stderr, "vseeds: cannot start GLFW (is there a display?)\n"), 1;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "VolumeSeeds", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return std::fprintf(stderr, "vseeds: cannot open an OpenGL 3.3 core window\n"), 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(headless ? 0 : 1);
    WindowInput input;
    glfwSetWindowUserPointer(window, &input);
    glfwSetDropCallback(window, on_drop);

    float sx = 1.0f, sy = 1.0f;
    glfwGetWindowContentScale(window, &sx, &sy);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    set_up_style(std::max(sy, 1.0f));
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    int code = 0;
    {
        Explorer explorer(options.explorer);
        FrameTimes times;
        const Clock::time_point start = Clock::now();
        int idle_frames = 0;
        bool was_idle = false;
        double last_input = 0.0;
        while (!glfwWindowShouldClose(window)) {
            // Sleep in the event wait when nothing is changing. While the renderer works and the
            // user does not, draw ~15 frames a second (any event wakes the wait at once): each
            // frame costs the UI thread CPU (under Xvfb, llvmpipe rasterises on the CPU: 60
            // frames a second took about a core from the renderer), and the image only changes
            // when a level arrives. Replays keep drawing every frame, as their timing expects.
            const bool quiet_render = !replay && explorer.rendering() && seconds_since(start) - last_input > 0.5;
            if (!headless && was_idle) glfwWaitEventsTimeout(0.25);
            else if (quiet_render) glfwWaitEventsTimeout(1.0 / 15.0);
            else glfwPollEvents();
            const Clock::time_point frame_start = Clock::now();
            const double now = seconds_since(start);
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ReplayActions actions;
            if (replay) actions = replay->advance(ImGui::GetIO(), now, was_idle);
            input.drops.insert(input.drops.end(), actions.drops.begin(), actions.drops.end());
            for (const std::string& path : input.drops) explorer.open_path(path);
            input.drops.clear();
            const bool rendering = explorer.rendering();

            ImGui::NewFrame();
            if (has_input(ImGui::GetIO())) last_input = now;
            explorer.frame(now);
            ImGui::Render();
            int fw = 0, fh = 0;
            glfwGetFramebufferSize(window, &fw, &fh);
            glViewport(0, 0, fw, fh);
            glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

            was_idle = explorer.idle(now);
            idle_frames = was_idle ? idle_frames + 1 : 0;
            const bool done = headless && (replay ? replay->finished() : idle_frames >= 3);
            try {
                if (!actions.screenshot.empty()) write_screenshot(actions.screenshot, window);
                if (!actions.state.empty()) write_state(actions.state, explorer, times);
                if (done && !options.screenshot.empty()) write_screenshot(options.screenshot, window);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "vseeds: %s\n", e.what());
                code = 1;
                break;
            }
            glfwSwapBuffers(window);
            times.add(seconds_since(frame_start) * 1000.0, rendering);
            if (done) break;
            if (headless && now > options.timeout_s) {
                std::fprintf(stderr, "vseeds: gave up after %.0f s waiting on %s\n", options.timeout_s,
                             replay ? replay->waiting_on().c_str() : "the renderer to go idle");
                code = 2;
                break;
            }
            // At most ~60 frames a second where swapping does not wait for the display (Xvfb).
            const double spent = seconds_since(frame_start);
            if (spent < 1.0 / 60.0) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / 60.0 - spent));
        }
        if (!options.state.empty()) {
            try {
                write_state(options.state, explorer, times);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "vseeds: %s\n", e.what());
                code = 1;
            }
        }
        if (headless) std::fprintf(stderr, "vseeds: frame times %s\n", times.summary().dump().c_str());
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}

}  // namespace vs::ui
