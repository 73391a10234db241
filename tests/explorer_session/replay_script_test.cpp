// Replay scripts without a window: parsing, bad events, and the input each frame carries.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "ui/session/replay_script.h"

namespace vs::testing {
namespace {

using nlohmann::json;
using namespace vs::ui;

Replay replay_of(const json& events) {
    std::vector<ReplayEvent> parsed;
    for (const json& e : events) parsed.push_back(parse_replay_event(e));
    return Replay(std::move(parsed));
}

TEST(ReplayScript, KeysAreLettersDigitsOrNamed) {
    EXPECT_EQ(parse_replay_key("c")->ascii, 'C');
    EXPECT_EQ(parse_replay_key("7")->ascii, '7');
    ASSERT_TRUE(parse_replay_key("Delete"));
    EXPECT_EQ(parse_replay_key("Delete")->ascii, 0);
    EXPECT_EQ(parse_replay_key("Delete")->named, NamedKey::Delete);
    EXPECT_FALSE(parse_replay_key("F13"));
    EXPECT_FALSE(parse_replay_key("%"));
}

TEST(ReplayScript, BadEventsAreRejectedWithTheReason) {
    auto message = [](const json& j) {
        try {
            parse_replay_event(j);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message({{"type", "jump"}}).find("unknown event type"), std::string::npos);
    EXPECT_NE(message({{"type", "key"}, {"key", "F13"}}).find("unknown key"), std::string::npos);
    EXPECT_NE(message({{"type", "down"}, {"button", 3}}).find("button"), std::string::npos);
    EXPECT_NE(message({{"type", "drop"}}).find("needs a \"path\""), std::string::npos);
    // Numbers out of range, fractional or not numbers at all, rather than cast silently.
    EXPECT_NE(message({{"type", "wait"}, {"frames", 1e10}}).find("\"frames\" must be an integer from 1 to"), std::string::npos);
    EXPECT_NE(message({{"type", "wait"}, {"frames", 2.5}}).find("\"frames\" must be an integer"), std::string::npos);
    EXPECT_NE(message({{"type", "wait"}, {"frames", 0}}).find("\"frames\""), std::string::npos);
    EXPECT_NE(message({{"type", "down"}, {"button", 1e10}}).find("\"button\""), std::string::npos);
    EXPECT_NE(message({{"type", "move"}, {"x", 1e300}, {"y", 0}}).find("\"x\" must be a number"), std::string::npos);
    EXPECT_NE(message({{"type", "wait"}, {"t", "soon"}}).find("\"t\" must be a number"), std::string::npos);
    EXPECT_EQ(message({{"type", "wait"}, {"frames", 1000}}), "accepted");
}

TEST(ReplayScript, AFileThatIsNotAnArrayNamesItself) {
    const std::string path = ::testing::TempDir() + "/not_a_replay.json";
    std::ofstream(path) << "{\"type\": \"move\"}";
    try {
        Replay r(path);
        FAIL() << "accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
}

TEST(ReplayScript, AKeyIsPressedForOneFrameWithItsModifiersAndReleasedTheNext) {
    Replay r = replay_of({{{"type", "move"}, {"x", 10}, {"y", 20}},
                          {{"type", "key"}, {"key", "Delete"}, {"ctrl", true}},
                          {{"type", "down"}, {"button", 1}}});
    ReplayInput f = r.advance(0.0, false);
    EXPECT_EQ(f.mouse_x, 10.0f);
    EXPECT_EQ(f.mouse_y, 20.0f);
    f = r.advance(0.1, false);
    ASSERT_TRUE(f.press);
    EXPECT_EQ(f.press->named, NamedKey::Delete);
    EXPECT_TRUE(f.ctrl);
    f = r.advance(0.2, false);
    EXPECT_FALSE(f.press);
    ASSERT_TRUE(f.release);
    EXPECT_FALSE(f.ctrl) << "a key's modifiers hold during that press only";
    EXPECT_FALSE(f.down[1]) << "the release takes a frame of its own";
    f = r.advance(0.3, false);
    EXPECT_TRUE(f.down[1]);
    EXPECT_EQ(f.mouse_x, 10.0f) << "the pointer stays where it was moved";
    EXPECT_TRUE(r.finished());
}

TEST(ReplayScript, ATapAndAClickPressAndReleaseInOneFrameAndAStallSaysHowLong) {
    Replay r = replay_of({{{"type", "tap"}, {"key", "Z"}, {"ctrl", true}},
                          {{"type", "click"}, {"button", 0}, {"x", 5}, {"y", 6}},
                          {{"type", "stall"}, {"ms", 250}},
                          {{"type", "close"}}});
    ReplayInput f = r.advance(0.0, false);
    ASSERT_TRUE(f.tap);
    EXPECT_EQ(f.tap->ascii, 'Z');
    EXPECT_TRUE(f.ctrl) << "held during the tap";
    EXPECT_FALSE(f.press);
    f = r.advance(0.1, false);
    EXPECT_FALSE(f.ctrl) << "and released with it";
    EXPECT_FALSE(f.release) << "a tap has no release frame of its own";
    EXPECT_EQ(f.click, 0);
    EXPECT_FALSE(f.down[0]) << "a click leaves the button up";
    EXPECT_EQ(f.mouse_x, 5.0f);
    EXPECT_EQ(r.advance(0.2, false).stall_ms, 250.0);
    EXPECT_TRUE(r.advance(0.3, false).close);
    EXPECT_TRUE(r.finished());
    EXPECT_THROW(parse_replay_event({{"type", "stall"}}), std::runtime_error) << "a stall needs its length";
    EXPECT_THROW(parse_replay_event({{"type", "tap"}, {"key", "F13"}}), std::runtime_error);
}

TEST(ReplayScript, WaitIdleWaitsForTwoIdleFramesAndWaitCountsFrames) {
    Replay r = replay_of({{{"type", "wait_idle"}}, {{"type", "wait"}, {"frames", 3}}, {{"type", "state"}, {"path", "s.json"}}});
    r.advance(0.0, true);
    r.advance(0.0, false);
    r.advance(0.0, true);
    EXPECT_EQ(r.waiting_on(), "event 0 (wait_idle)");
    r.advance(0.0, true);
    EXPECT_EQ(r.waiting_on(), "event 1 (wait)");
    r.advance(0.0, false);
    r.advance(0.0, false);
    EXPECT_EQ(r.waiting_on(), "event 1 (wait)");
    r.advance(0.0, false);
    EXPECT_EQ(r.advance(0.0, false).state, "s.json");
    EXPECT_TRUE(r.finished());
}

TEST(ReplayScript, WaitFileWaitsUntilThePathExists) {
    const std::string path = ::testing::TempDir() + "vseeds_replay_wait_file";
    std::remove(path.c_str());
    Replay r = replay_of({{{"type", "wait_file"}, {"path", path}}, {{"type", "state"}, {"path", "s.json"}}});
    EXPECT_EQ(r.advance(0.0, true).state, "");
    EXPECT_EQ(r.advance(0.0, true).state, "");
    EXPECT_EQ(r.waiting_on(), "event 0 (wait_file)");
    std::ofstream(path) << "go";
    r.advance(0.0, false);
    EXPECT_EQ(r.advance(0.0, false).state, "s.json");
    EXPECT_TRUE(r.finished());
    std::remove(path.c_str());
    EXPECT_THROW(parse_replay_event({{"type", "wait_file"}}), std::runtime_error) << "it needs its path";
}

TEST(ReplayScript, TimedEventsWaitForTheirTime) {
    Replay r = replay_of({{{"type", "drop"}, {"path", "x.raw"}, {"t", 1.0}}});
    EXPECT_TRUE(r.advance(5.0, false).drops.empty()) << "the first frame starts the clock";
    EXPECT_TRUE(r.advance(5.5, false).drops.empty());
    EXPECT_EQ(r.advance(6.0, false).drops, std::vector<std::string>{"x.raw"});
}

}  // namespace
}  // namespace vs::testing
