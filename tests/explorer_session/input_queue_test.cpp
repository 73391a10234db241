// The input queue without a window: taps that arrive within one frame reach separate frames,
// a shortcut after Return waits a frame, clicks are seen where they happened.
#include <gtest/gtest.h>

#include "ui/session/input_queue.h"

namespace vs::testing {
namespace {

using namespace vs::ui;
using Keys = std::vector<std::pair<int, bool>>;

constexpr int kCtrl = 341, kZ = 90, kEnter = 257, kX = 88;

TEST(InputQueue, AKeyTappedWithinOneFrameIsPressedInOneFrameAndReleasedInTheNext) {
    InputQueue q;
    q.key(kCtrl, true, true);
    q.key(kZ, true);
    q.key(kZ, false);
    q.key(kCtrl, false, true);
    EXPECT_EQ(q.next_frame().keys, (Keys{{kCtrl, true}, {kZ, true}})) << "the modifier and the key together";
    EXPECT_FALSE(q.empty());
    EXPECT_EQ(q.next_frame().keys, (Keys{{kZ, false}, {kCtrl, false}}));
    EXPECT_TRUE(q.empty());
    EXPECT_TRUE(q.next_frame().keys.empty());
}

TEST(InputQueue, AShortcutAfterReturnWaitsForTheFrameAfterReturn) {
    InputQueue q;
    q.key(kEnter, true);
    q.key(kEnter, false);
    q.key(kX, true);
    q.character('x');
    q.key(kX, false);
    EXPECT_EQ(q.next_frame().keys, (Keys{{kEnter, true}}));
    const InputFrame second = q.next_frame();
    EXPECT_EQ(second.keys, (Keys{{kEnter, false}, {kX, true}}));
    EXPECT_EQ(second.characters, std::vector<unsigned int>{'x'}) << "the character goes with its key";
    EXPECT_EQ(q.next_frame().keys, (Keys{{kX, false}}));
}

TEST(InputQueue, AClickWithinOneFrameIsDownInOneFrameAndUpInTheNextWhereItHappened) {
    InputQueue q;
    q.move({10.0f, 20.0f});
    q.button(0, true);
    q.button(0, false);
    q.move({50.0f, 60.0f});
    InputFrame f = q.next_frame();
    EXPECT_TRUE(f.buttons[0]);
    EXPECT_TRUE(f.button_changed);
    EXPECT_EQ(f.pointer, glm::vec2(10.0f, 20.0f));
    f = q.next_frame();
    EXPECT_FALSE(f.buttons[0]);
    EXPECT_EQ(f.pointer, glm::vec2(10.0f, 20.0f)) << "the release too, before the pointer moves on";
    f = q.next_frame();
    EXPECT_EQ(f.pointer, glm::vec2(50.0f, 60.0f));
    EXPECT_FALSE(f.button_changed);
}

TEST(InputQueue, MovesWheelAndTextInOneFrameCoalesce) {
    InputQueue q;
    q.move({1.0f, 1.0f});
    q.wheel({0.0f, 1.0f});
    q.move({2.0f, 3.0f});
    q.wheel({0.0f, 2.0f});
    for (const char c : std::string("abc")) q.character(static_cast<unsigned char>(c));
    const InputFrame f = q.next_frame();
    EXPECT_EQ(f.pointer, glm::vec2(2.0f, 3.0f));
    EXPECT_EQ(f.wheel, glm::vec2(0.0f, 3.0f));
    EXPECT_EQ(f.characters.size(), 3u);
    EXPECT_TRUE(q.empty());
}

TEST(InputQueue, ThePointerIsGoneWhenItLeavesUnlessAButtonHoldsIt) {
    InputQueue q;
    q.move({5.0f, 5.0f});
    q.pointer_inside(false);
    EXPECT_FALSE(q.next_frame().pointer);
    q.pointer_inside(true);
    q.button(0, true);
    q.pointer_inside(false);
    EXPECT_TRUE(q.next_frame().pointer);
    EXPECT_TRUE(q.next_frame().pointer) << "dragging outside the window keeps the pointer";
}

TEST(InputQueue, EventsThatChangeNothingAreDroppedAndTheTailStateIsKnown) {
    InputQueue q;
    q.key(kZ, false);
    q.button(1, false);
    q.key(9999, true);
    EXPECT_TRUE(q.empty());
    q.key(kZ, true);
    q.key(kZ, true);  // an auto-repeat
    EXPECT_TRUE(q.key_down_after(kZ));
    EXPECT_FALSE(q.key_down_after(kX));
    q.next_frame();
    EXPECT_TRUE(q.empty());
}

}  // namespace
}  // namespace vs::testing
