// Built-in analytic volumes shared by tests, benchmarks and the demo: known answers, no files.
#pragma once

#include <functional>
#include <string>

#include <glm/vec3.hpp>

#include "core/volume/volume.h"

namespace vs {

// Every voxel equal to `value`.
VolumePtr make_uniform_phantom(glm::ivec3 size, float value);
// v = 1 - |p - c| / R: 1 at the centre, 0 on the sphere, negative outside; c is the box centre
// and R = sphere_phantom_radius(size) in voxel (= world) units.
VolumePtr make_sphere_phantom(glm::ivec3 size);
double sphere_phantom_radius(glm::ivec3 size);
// Marschner & Lobb's test signal (fM = 6, alpha = 0.25) over [-1,1]^3; values in [0,1].
VolumePtr make_marschner_lobb_phantom(glm::ivec3 size);
double marschner_lobb(double x, double y, double z);
// A CT-like head (air 0, soft tissue ~1040, brain 1035, ventricles 1005, vessels 1300,
// skull 2400) with spacing (1,1,2), like the paper's CT head; default 256x256x128.
VolumePtr make_head_phantom(glm::ivec3 size);

// Builds a phantom by name ("uniform", "sphere", "marschner-lobb", "head"); size (0,0,0) means
// the phantom's default. Throws std::invalid_argument naming an unknown phantom.
VolumePtr make_phantom(const std::string& name, glm::ivec3 size, float value);
glm::ivec3 default_phantom_size(const std::string& name);

// A phantom as a function of the voxel index, for writing volumes too big to build in memory
// (core/io/phantom_writer.h): the same values make_phantom's volume holds.
struct PhantomField {
    std::string name;
    glm::dvec3 spacing;
    std::function<float(int, int, int)> value;
    ScalarType source_type = ScalarType::f32;  // what make_phantom's volume says it was
};
// Throws std::invalid_argument naming an unknown phantom.
PhantomField phantom_field(const std::string& name, glm::ivec3 size, float value = 0.0f);

// The voxels of `box` (whole-grid indices inside a grid of `size`, (0,0,0) for the default) of
// the phantom make_phantom builds: the same values, evaluated only at the box's voxels, as a
// volume placed where the box sits (as copy_box would place it). For a data-parallel render of a
// phantom too big for one machine. Throws std::invalid_argument for an unknown phantom or a box
// outside the grid, std::runtime_error when the box does not fit in memory.
VolumePtr make_phantom_box(const std::string& name, glm::ivec3 size, float value, const GridBox& box);

}  // namespace vs
