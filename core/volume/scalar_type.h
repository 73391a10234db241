// The scalar types voxel data can have in a file.
#pragma once

#include <cstddef>

namespace vs {

// The scalar type the data had in its file; the Volume keeps it at that width where it can
// (core/volume/voxel_storage.h).
enum class ScalarType { u8, i8, u16, i16, u32, i32, f32, f64 };

const char* scalar_type_name(ScalarType t);
std::size_t scalar_type_size(ScalarType t);

}  // namespace vs
