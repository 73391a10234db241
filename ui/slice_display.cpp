// Drawing the slice with our own program in the middle of ImGui's draw list, then handing the
// GL state back to ImGui's backend (ImDrawCallback_ResetRenderState).
#include "slice_display.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/maps/transfer_function.h"
#include "embedded_shaders.h"
#include "ui/gl.h"

namespace vs::ui {
namespace {

// Fine enough that a 40-unit brain window over a 4000-unit CT range still spans 40 texels.
constexpr int kLutSize = 4096;

GLuint compile(GLenum type, const char* source) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("slice shader does not compile: ") + log);
    }
    return s;
}

GLuint make_texture(GLint filter) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

}  // namespace

SliceDisplay::SliceDisplay() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kShader_slice_vert);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kShader_slice_frag);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("slice shaders do not link");
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);  // the quad's corners come from gl_VertexID; core GL still needs a VAO
    vao_ = vao;
    slice_tex_ = make_texture(GL_LINEAR);
    lut_tex_ = make_texture(GL_LINEAR);
    labels_tex_ = make_texture(GL_NEAREST);  // labels are categories: no blending between pixels
}

SliceDisplay::~SliceDisplay() {
    const GLuint textures[3] = {slice_tex_, lut_tex_, labels_tex_};
    glDeleteTextures(3, textures);
    const GLuint vao = vao_;
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program_);
}

void SliceDisplay::upload_slice(const SliceImage& slice) {
    std::vector<float> rg(slice.value.size() * 2);
    for (std::size_t i = 0; i < slice.value.size(); ++i) {
        rg[2 * i] = slice.value[i];
        rg[2 * i + 1] = slice.inside[i];
    }
    glBindTexture(GL_TEXTURE_2D, slice_tex_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, slice.width, slice.height, 0, GL_RG, GL_FLOAT, rg.data());
    slice_width_ = slice.width;
    slice_height_ = slice.height;
}

void SliceDisplay::upload_maps(const ColourMapSettings& colour, const OpacityMapSettings& opacity, ValueRange range) {
    const ColourFunction c(colour, range);
    const OpacityFunction a(opacity, range);
    std::vector<float> rgba(4 * kLutSize);
    for (int i = 0; i < kLutSize; ++i) {
        const double v = range.min + double(range.span()) * i / (kLutSize - 1);
        const glm::dvec3 rgb = c(v);
        rgba[4 * i + 0] = float(rgb.x);
        rgba[4 * i + 1] = float(rgb.y);
        rgba[4 * i + 2] = float(rgb.z);
        rgba[4 * i + 3] = float(a(v));
    }
    upload_lut(rgba);
}

void SliceDisplay::upload_window(WindowLevel window, ValueRange range) {
    std::vector<float> rgba(4 * kLutSize, 1.0f);
    for (int i = 0; i < kLutSize; ++i) {
        const double v = range.min + double(range.span()) * i / (kLutSize - 1);
        rgba[4 * i + 0] = rgba[4 * i + 1] = rgba[4 * i + 2] = float(window_grey(v, window));
    }
    upload_lut(rgba);
}

void SliceDisplay::upload_lut(const std::vector<float>& rgba) {
    glBindTexture(GL_TEXTURE_2D, lut_tex_);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kLutSize, 1, 0, GL_RGBA, GL_FLOAT, rgba.data());
}

void SliceDisplay::upload_labels(const std::vector<std::uint32_t>& rgba, int w, int h) {
    has_labels_ = !rgba.empty() && rgba.size() == std::size_t(w) * std::size_t(h);
    if (!has_labels_) return;
    glBindTexture(GL_TEXTURE_2D, labels_tex_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
}

void SliceDisplay::draw(ImDrawList* list, ImVec2 min, ImVec2 max, glm::vec3 outside) {
    if (!has_slice()) return;
    min_ = min;
    max_ = max;
    outside_ = outside;
    list->AddCallback(&SliceDisplay::draw_callback, this);
    list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
    // Row 0 of the layer is the slice's top row, as ImGui's texture coordinates have it.
    if (has_labels_) list->AddImage(ImTextureID(std::intptr_t(labels_tex_)), min, max);
}

void SliceDisplay::draw_callback(const ImDrawList*, const ImDrawCmd* cmd) {
    const auto* self = static_cast<const SliceDisplay*>(cmd->UserCallbackData);
    const ImDrawData* dd = ImGui::GetDrawData();
    const ImVec2 scale = dd->FramebufferScale;
    const float fb_h = dd->DisplaySize.y * scale.y;
    auto to_fb_x = [&](float x) { return int((x - dd->DisplayPos.x) * scale.x + 0.5f); };
    auto to_fb_y = [&](float y) { return int(fb_h - (y - dd->DisplayPos.y) * scale.y + 0.5f); };
    // GL's window origin is the bottom left; ImGui's the top left.
    glViewport(to_fb_x(self->min_.x), to_fb_y(self->max_.y), to_fb_x(self->max_.x) - to_fb_x(self->min_.x),
               to_fb_y(self->min_.y) - to_fb_y(self->max_.y));
    glEnable(GL_SCISSOR_TEST);
    glScissor(to_fb_x(cmd->ClipRect.x), to_fb_y(cmd->ClipRect.w), to_fb_x(cmd->ClipRect.z) - to_fb_x(cmd->ClipRect.x),
              to_fb_y(cmd->ClipRect.y) - to_fb_y(cmd->ClipRect.w));
    glDisable(GL_BLEND);
    glUseProgram(self->program_);
    glBindVertexArray(self->vao_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, self->slice_tex_);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, self->lut_tex_);
    glUniform1i(glGetUniformLocation(self->program_, "slice"), 0);
    glUniform1i(glGetUniformLocation(self->program_, "lut"), 1);
    glUniform1f(glGetUniformLocation(self->program_, "lut_texels"), float(kLutSize));
    glUniform3f(glGetUniformLocation(self->program_, "outside"), self->outside_.x, self->outside_.y, self->outside_.z);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_BLEND);
}

}  // namespace vs::ui
