// Building the shade table over all normal codes, and shading samples from it.
#include "shade_table.h"

#include "core/util/parallel_for.h"

namespace vs {

void ShadeTable::prepare(const Shader& shader, const Camera& camera) {
    shader_ = shader;
    const glm::dvec3 eye = camera.eye_dir();
    const ShadeTableKey key{shader.ka, shader.kd, shader.ks, shader.m, shader.two_sided, shader.light,
                            eye, camera.perspective() && shader.ks != 0.0};
    if (key_ != key) build(key);
}

void ShadeTable::build(const ShadeTableKey& key) {
    entries_.resize(normal_code::kCodes);
    Shader phong = shader_;
    if (key.per_ray_specular) phong.ks = 0.0;  // shade() adds each ray's highlight
    glm::vec3 h;
    const bool specular = phong.half_vector(glm::vec3(key.eye), h);
    // 65536 entries in rows of 256 codes, the rows in parallel: a lighting edit's re-composite
    // waits for this, so it must cost far less than the composite itself.
    parallel_for(0, normal_code::kSide, [&](int row) {
        constexpr int kBlock = Shader::kShadeLanes;
        alignas(64) std::uint16_t code[kBlock];
        alignas(64) float nx[kBlock], ny[kBlock], nz[kBlock], lit[kBlock];
        for (int c0 = row * normal_code::kSide; c0 < (row + 1) * normal_code::kSide; c0 += kBlock) {
            for (int j = 0; j < kBlock; ++j) {
                code[j] = std::uint16_t(c0 + j);
                lit[j] = code[j] == normal_code::kNone ? 0.0f : 1.0f;
            }
            normal_code::decode(code, kBlock, nx, ny, nz);
            phong.phong_lanes(nx, ny, nz, lit, specular, h, &entries_[std::size_t(c0)], kBlock);
        }
    });
    key_ = key;
}

void ShadeTable::shade(const std::uint16_t* __restrict code, const float* __restrict depth, const glm::vec3& eye,
                       int n, float* __restrict out) const {
    const float* table = entries_.data();
    for (int j = 0; j < n; ++j) out[j] = table[code[j]];
    if (key_->per_ray_specular) {
        glm::vec3 h;
        if (shader_.half_vector(eye, h)) {
            constexpr int kBlock = Shader::kShadeLanes;
            for (int j0 = 0; j0 < n; j0 += kBlock) {
                const int lanes = n - j0 < kBlock ? n - j0 : kBlock;
                alignas(64) float nx[kBlock], ny[kBlock], nz[kBlock], lit[kBlock];
                normal_code::decode(code + j0, lanes, nx, ny, nz);
                for (int j = 0; j < lanes; ++j) lit[j] = code[j0 + j] == normal_code::kNone ? 0.0f : 1.0f;
                shader_.add_specular(nx, ny, nz, lit, h, out + j0, lanes);
            }
        }
    }
    if (shader_.depth_cue) shader_.depth_cue_lanes(depth, out, n);
}

}  // namespace vs
