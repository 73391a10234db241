// The window and frame loop around the Explorer, plus the headless replay/screenshot/state modes.
#include "app.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "core/util/atomic_file.h"
#include "core/util/escaped_text.h"
#include "core/util/image_io.h"
#include "ui/gl.h"
#include "ui/gl_context.h"
#include "ui/replay.h"
#include "ui/window_input.h"
#include "ui/session/frame_times.h"

namespace vs::ui {
namespace {

using Clock = std::chrono::steady_clock;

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
    // What the last frame gave OpenGL to draw: under a software rasteriser its cost follows these.
    const ImGuiIO& io = ImGui::GetIO();
    j["draw"] = {{"vertices", io.MetricsRenderVertices}, {"indices", io.MetricsRenderIndices},
                 {"windows", io.MetricsRenderWindows}};
    // A state dump reports; a file name that is not UTF-8 shows with U+FFFD for its bad bytes.
    write_file_atomically(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n');
}

// The panes draw no background of their own (begin_pane): the frame is cleared to the colour
// a window background would have had over the desktop colour beneath it.
ImVec4 window_clear_colour() {
    const ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    const ImVec4 desk(0.08f, 0.08f, 0.09f, 1.0f);
    auto over = [&](float c, float d) { return c * bg.w + d * (1.0f - bg.w); };
    return ImVec4(over(bg.x, desk.x), over(bg.y, desk.y), over(bg.z, desk.z), 1.0f);
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Whether this frame carries input: pointer motion, wheel, a button or a drag held, typing.
bool has_input(const ImGuiIO& io) {
    return io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f || io.MouseWheel != 0.0f ||
           io.MouseWheelH != 0.0f || ImGui::IsAnyMouseDown() || ImGui::IsAnyItemActive() ||
           !io.InputQueueCharacters.empty();
}

// The window with a current OpenGL 3.3 core context, or null (reported on stderr).
GLFWwindow* open_window(const AppOptions& options, bool headless) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) return std::fprintf(stderr, "vseeds: cannot start GLFW (is there a display?)\n"), nullptr;
    hint_gl_context();
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "VolumeSeeds", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return std::fprintf(stderr, "vseeds: cannot open an OpenGL 3.3 core window\n"), nullptr;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(headless ? 0 : 1);
    float sx = 1.0f, sy = 1.0f;
    glfwGetWindowContentScale(window, &sx, &sy);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    // The monitor's content scale (GLFW reports it for HiDPI screens and desktop scaling) unless
    // the user chose one; below 1 text becomes unreadable, so the monitor's is not taken below 1.
    set_up_style(options.ui_scale > 0.0f ? options.ui_scale : std::max(sy, 1.0f));
    // Our own callbacks feed the input queue (ui/window_input.h), which writes ImGui's input.
    ImGui_ImplGlfw_InitForOpenGL(window, false);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    return window;
}

void close_window(GLFWwindow* window) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
}

// The frame loop around one Explorer: input, one explorer frame, drawing, the headless
// outputs, and pacing.
class FrameLoop {
public:
    FrameLoop(const AppOptions& options, std::optional<Replay>& replay, GLFWwindow* window)
        : options_(options), replay_(replay), window_(window), headless_(replay || !options.screenshot.empty()),
          explorer_(options.explorer) {
        attach_window_input(window, &input_);
    }
    ~FrameLoop() { attach_window_input(window_, nullptr); }

    // Runs until the window closes or a headless run is done; returns the exit code.
    int run() {
        int code = 0;
        while ((code = frame()) < 0) {}
        code = std::max(code, 0);
        if (!options_.state.empty() && !write_outputs("", options_.state)) code = 1;
        if (headless_) std::fprintf(stderr, "vseeds: frame times %s\n", times_.summary().dump().c_str());
        return code;
    }

private:
    // Sleep in the event wait when nothing is changing. While the renderer works and the user
    // does not, draw ~15 frames a second (any event wakes the wait at once): each frame costs
    // the UI thread CPU (under Xvfb, llvmpipe rasterises on the CPU: 60 frames a second took
    // about a core from the renderer), and the image only changes when a level arrives.
    // Replays keep drawing every frame, as their timing expects.
    void wait_for_events() {
        const bool quiet_render = !replay_ && explorer_.rendering() && seconds_since(start_) - last_input_ > 0.5;
        if (!input_.queue.empty()) glfwPollEvents();  // queued input waits for no event
        else if (!headless_ && was_idle_) glfwWaitEventsTimeout(0.25);
        else if (quiet_render) glfwWaitEventsTimeout(1.0 / 15.0);
        else glfwPollEvents();
    }

    // One frame; -1 to go on, else the exit code.
    int frame() {
        wait_for_events();
        const Clock::time_point frame_start = Clock::now();
        const double now = seconds_since(start_);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ReplayInput replayed;
        if (replay_) {
            replayed = replay_->advance(now, was_idle_);
            queue_replay_input(replayed, input_.queue);
            if (replayed.close) glfwSetWindowShouldClose(window_, GLFW_TRUE);
        }
        write_input_frame(input_.queue.next_frame(), ImGui::GetIO());
        // Closing the window is a quit request: the explorer asks about unsaved changes first.
        if (glfwWindowShouldClose(window_)) {
            glfwSetWindowShouldClose(window_, GLFW_FALSE);
            explorer_.request_quit();
        }
        input_.drops.insert(input_.drops.end(), replayed.drops.begin(), replayed.drops.end());
        for (const std::string& path : input_.drops) explorer_.open_path(path);
        input_.drops.clear();
        const bool rendering = explorer_.rendering();
        ImGui::NewFrame();
        if (has_input(ImGui::GetIO())) last_input_ = now;
        explorer_.frame(now);
        draw();
        if (replayed.stall_ms > 0.0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(replayed.stall_ms));
        was_idle_ = explorer_.idle(now) && input_.queue.empty();
        idle_frames_ = was_idle_ ? idle_frames_ + 1 : 0;
        if (explorer_.quit_confirmed()) return 0;
        const bool done = headless_ && (replay_ ? replay_->finished() && input_.queue.empty() : idle_frames_ >= 3);
        if (!write_outputs(replayed.screenshot, replayed.state) ||
            (done && !options_.screenshot.empty() && !write_outputs(options_.screenshot, "")))
            return 1;
        glfwSwapBuffers(window_);
        times_.add(seconds_since(frame_start) * 1000.0, rendering);
        if (done) return 0;
        if (headless_ && now > options_.timeout_s) {
            std::fprintf(stderr, "vseeds: gave up after %.0f s waiting on %s\n", options_.timeout_s,
                         replay_ ? replay_->waiting_on().c_str() : "the renderer to go idle");
            return 2;
        }
        // At most ~60 frames a second where swapping does not wait for the display (Xvfb).
        const double spent = seconds_since(frame_start);
        if (spent < 1.0 / 60.0) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / 60.0 - spent));
        return -1;
    }

    void draw() {
        ImGui::Render();
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(window_, &fw, &fh);
        glViewport(0, 0, fw, fh);
        const ImVec4 clear = window_clear_colour();
        glClearColor(clear.x, clear.y, clear.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }

    // Writes a screenshot and a state dump where named; false (reported) when one failed.
    bool write_outputs(const std::string& screenshot, const std::string& state) {
        try {
            if (!screenshot.empty()) write_screenshot(screenshot, window_);
            if (!state.empty()) write_state(state, explorer_, times_);
            return true;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "vseeds: %s\n", one_line(e.what()).c_str());
            return false;
        }
    }

    const AppOptions& options_;
    std::optional<Replay>& replay_;
    GLFWwindow* window_;
    const bool headless_;
    WindowInput input_;
    Explorer explorer_;
    FrameTimes times_;
    const Clock::time_point start_ = Clock::now();
    int idle_frames_ = 0;
    bool was_idle_ = false;
    double last_input_ = 0.0;
};

}  // namespace

int run_app(const AppOptions& options) {
    std::optional<Replay> replay;
    try {
        if (!options.replay.empty()) replay.emplace(options.replay);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "vseeds: %s\n", one_line(e.what()).c_str());  // a path may hold a newline
        return 1;
    }
    GLFWwindow* window = open_window(options, replay || !options.screenshot.empty());
    if (!window) return 1;
    int code = 0;
    {
        FrameLoop loop(options, replay, window);  // the explorer's GL objects go before the context
        code = loop.run();
    }
    close_window(window);
    return code;
}

}  // namespace vs::ui
