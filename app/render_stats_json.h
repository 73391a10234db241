// A render's statistics as the JSON vseeds-render's --stats writes and vseeds-server sends.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/render/render_types.h"

namespace vs {

// `out`: the image file the render went to ("" for none).
nlohmann::json stats_json(const RenderStats& s, const std::string& out);

}  // namespace vs
