// Writing a phantom straight to a raw file, slab by slab, for volumes too big to build in memory.
#pragma once

#include <functional>
#include <string>

#include <glm/vec3.hpp>

#include "core/io/phantoms.h"

namespace vs::io {

// "head_1024x1024x1024_uint16.raw": the Open SciVis raw naming the raw reader understands.
std::string phantom_raw_name(const std::string& phantom, glm::ivec3 size, ScalarType type);

// Writes `field` over `size` voxels as little-endian `type` samples (u8, i8, u16, i16 or f32;
// integers rounded and clamped to the type's range) to `path`, a few slices at a time, so the
// memory used stays a few MB whatever the size. It writes to `path`.partial and renames that
// when complete, so a failed or cancelled write never leaves a half file under the final
// name. `progress(fraction)` is called after each slab; it may throw to cancel. Throws
// std::runtime_error naming the file on a write failure, std::invalid_argument for another type.
void write_phantom_raw(const PhantomField& field, glm::ivec3 size, ScalarType type, const std::string& path,
                       const std::function<void(double)>& progress = {});

}  // namespace vs::io
