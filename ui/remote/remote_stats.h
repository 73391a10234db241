// A done frame's stats (as vseeds-render --stats writes them) read back into RenderStats, so
// the status line shows a remote render as it shows a local one.
#pragma once

#include <nlohmann/json.hpp>

#include "core/render/render_types.h"

namespace vs::server {

// Fields the server did not send keep their defaults; a wrong type throws nlohmann's exception.
RenderStats stats_from_json(const nlohmann::json& stats);

}  // namespace vs::server
