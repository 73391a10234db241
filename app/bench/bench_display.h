// Display as the explorer does it, for vseeds-bench --remote: each update's dirty rectangle uploaded into a float texture (ui/image_texture) of a hidden window's GL context.
#pragma once

#include <memory>
#include <string>

#include "core/util/image.h"

namespace vs::bench {

class DisplayTimer {
public:
    // Opens a hidden GLFW window with an OpenGL 3.3 core context, current on this thread; when
    // there is no display (or the bench was built without the UI) available() is false and
    // why_not() says why.
    DisplayTimer();
    ~DisplayTimer();
    DisplayTimer(const DisplayTimer&) = delete;
    DisplayTimer& operator=(const DisplayTimer&) = delete;

    bool available() const { return why_not_.empty(); }
    const std::string& why_not() const { return why_not_; }
    // Uploads `dirty` of `image` as the explorer's render view does, then waits for GL to have
    // done it (glFinish: the explorer's own timer stops when the call returns); its ms.
    double upload(const Image& image, const Rect& dirty);

private:
    struct Context;
    std::unique_ptr<Context> context_;
    std::string why_not_;
};

}  // namespace vs::bench
