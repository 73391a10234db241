// A replay's input (ui/session/replay_script.h) as events in the input queue, with GLFW's key
// codes: replayed input takes the same path through the queue as real input.
#pragma once

#include "ui/session/input_queue.h"
#include "ui/session/replay_script.h"

namespace vs::ui {

// The GLFW key code of a replay key.
int glfw_key(const ReplayKey& key);

// Queues what changed between the queue's state and the replay's for this frame, in the order a
// user makes it: the pointer, modifiers going down, the key's release and press, a tap, the
// buttons, a click, modifiers going up, then text and the wheel.
void queue_replay_input(const ReplayInput& input, InputQueue& queue);

}  // namespace vs::ui
