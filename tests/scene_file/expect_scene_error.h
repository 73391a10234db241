// The check the scene file suites share: a scene that must be refused, with a message naming its problem.
#pragma once

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/scene_file/scene_json.h"

namespace vs {

// Parses and validates `text`; fails the test unless that throws a SceneError whose message
// holds `fragment`.
inline void expect_error(const std::string& text, const std::string& fragment) {
    try {
        validate_scene(scene_from_json(nlohmann::json::parse(text)));
        ADD_FAILURE() << "accepted: " << text;
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
            << "message \"" << e.what() << "\" lacks \"" << fragment << "\"";
    }
}

}  // namespace vs
