// Whether a scene can be rendered: ranges and consistency, with errors that name the key.
#pragma once

#include <stdexcept>
#include <string>

#include "core/scene/scene.h"

namespace vs {

// Any problem with a scene: the message names the key and what is wrong with it.
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Checks ranges and consistency (k > 0, image size, step, ...); throws SceneError.
void validate_scene(const Scene& scene);

}  // namespace vs
