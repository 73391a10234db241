// The OpenGL context the explorer draws with, asked of GLFW before its window is made.
#pragma once

#include <GLFW/glfw3.h>

namespace vs::ui {

// OpenGL 3.3 core, forward compatible: what ImGui's OpenGL 3 backend and the slicer's shaders
// need (the explorer's window, and vseeds-bench's hidden one that times texture uploads).
inline void hint_gl_context() {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
}

}  // namespace vs::ui
