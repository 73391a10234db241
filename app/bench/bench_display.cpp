// The display stage of vseeds-bench --remote under a hidden GLFW window (built where the explorer is).
#include "bench_display.h"

#include <GLFW/glfw3.h>

#include "ui/gl.h"
#include "ui/gl_context.h"
#include "core/util/elapsed.h"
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
    ui::hint_gl_context();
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
    const auto start = SteadyClock::now();
    context_->texture->upload(image, dirty);
    glFinish();
    return ms_since(start);
}

}  // namespace vs::bench
