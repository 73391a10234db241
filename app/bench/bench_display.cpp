// The display stage of vseeds-bench --remote under a hidden GLFW window (built where the explorer is).
#include "bench_display.h"

#include <chrono>

#include <GLFW/glfw3.h>

#include "ui/gl.h"
#include "ui/image_texture.h"

namespace vs::bench {

struct DisplayTimer::Context {
    GLFWwindow* window = nullptr;
    std::unique_ptr<ui::ImageTexture> texture;
};

DisplayTimer::DisplayTimer() {
    if (!glfwInit()) {
        why_not_ = "GLFW cannot start (no display: run the bench under xvfb-run or on a desktop)";
        return;
    }
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(64, 64, "vseeds-bench", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        why_not_ = "no OpenGL 3.3 core context could be made";
        return;
    }
    glfwMakeContextCurrent(window);
    context_ = std::make_unique<Context>();
    context_->window = window;
    context_->texture = std::make_unique<ui::ImageTexture>();
}

DisplayTimer::~DisplayTimer() {
    if (!context_) return;
    context_->texture.reset();  // its texture goes while the context is current
    glfwDestroyWindow(context_->window);
    glfwTerminate();
}

double DisplayTimer::upload(const Image& image, const Rect& dirty) {
    if (!context_) return 0.0;
    const auto start = std::chrono::steady_clock::now();
    context_->texture->upload(image, dirty);
    glFinish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace vs::bench
