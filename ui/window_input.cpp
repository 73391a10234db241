// GLFW's input callbacks into the queue, and the queue's frames into ImGui's IO.
#include "window_input.h"

#include <cfloat>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

namespace vs::ui {
namespace {

WindowInput* input_of(GLFWwindow* window) { return static_cast<WindowInput*>(glfwGetWindowUserPointer(window)); }

void on_key(GLFWwindow* window, int key, int, int action, int) {
    // Auto-repeat is Dear ImGui's to make, from how long a key is held.
    if (WindowInput* in = input_of(window); in && action != GLFW_REPEAT)
        in->queue.key(key, action == GLFW_PRESS, is_modifier_key(key));
}

void on_char(GLFWwindow* window, unsigned int c) {
    if (WindowInput* in = input_of(window)) in->queue.character(c);
}

void on_button(GLFWwindow* window, int button, int action, int) {
    if (WindowInput* in = input_of(window)) in->queue.button(button, action == GLFW_PRESS);
}

void on_cursor(GLFWwindow* window, double x, double y) {
    if (WindowInput* in = input_of(window)) in->queue.move(glm::vec2(float(x), float(y)));
}

void on_scroll(GLFWwindow* window, double dx, double dy) {
    if (WindowInput* in = input_of(window)) in->queue.wheel(glm::vec2(float(dx), float(dy)));
}

void on_enter(GLFWwindow* window, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(window, entered);
    if (WindowInput* in = input_of(window)) in->queue.pointer_inside(entered != 0);
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
    WindowInput* in = input_of(window);
    if (!in) return;  // before the frame loop runs, or after it ended
    for (int i = 0; i < count; ++i) in->drops.emplace_back(paths[i]);
}

}  // namespace

bool is_modifier_key(int key) { return key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER; }

void attach_window_input(GLFWwindow* window, WindowInput* input) {
    glfwSetWindowUserPointer(window, input);
    if (!input) return;
    glfwSetKeyCallback(window, on_key);
    glfwSetCharCallback(window, on_char);
    glfwSetMouseButtonCallback(window, on_button);
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetCursorEnterCallback(window, on_enter);
    glfwSetWindowFocusCallback(window, ImGui_ImplGlfw_WindowFocusCallback);
    glfwSetDropCallback(window, on_drop);
    if (glfwGetWindowAttrib(window, GLFW_HOVERED)) {  // no motion yet, but the pointer is over the window
        double x = 0.0, y = 0.0;
        glfwGetCursorPos(window, &x, &y);
        input->queue.move(glm::vec2(float(x), float(y)));
    }
}

void write_input_frame(const InputFrame& frame, ImGuiIO& io) {
    for (const auto& [key, down] : frame.keys) io.KeysDown[key] = down;
    auto held = [&io](int a, int b) { return io.KeysDown[a] || io.KeysDown[b]; };
    io.KeyCtrl = held(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
    io.KeyShift = held(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
    io.KeyAlt = held(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
    io.KeySuper = held(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
    for (const unsigned int c : frame.characters) io.AddInputCharacter(c);
    for (int b = 0; b < kInputButtons; ++b) io.MouseDown[b] = frame.buttons[std::size_t(b)];
    io.MouseWheelH += frame.wheel.x;
    io.MouseWheel += frame.wheel.y;
    io.MousePos = frame.pointer ? ImVec2(frame.pointer->x, frame.pointer->y) : ImVec2(-FLT_MAX, -FLT_MAX);
}

}  // namespace vs::ui
