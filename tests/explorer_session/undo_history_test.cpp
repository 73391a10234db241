// The undo history's stacks and the gesture rule that coalesces a drag into one entry.
#include <gtest/gtest.h>

#include "test_support.h"
#include "ui/session/undo_history.h"

namespace vs::testing {
namespace {

using namespace vs::ui;

// A snapshot whose matte mn names it.
SceneSnapshot with_mn(double mn, int selected = -1) {
    Scene s = small_head_scene(8);
    s.matte.mn = mn;
    return {std::make_shared<const Scene>(std::move(s)), selected};
}

double mn_of(const std::optional<SceneSnapshot>& s) { return s ? s->scene->matte.mn : -1.0; }

TEST(UndoHistory, UndoAndRedoWalkBackAndForthThroughCommits) {
    UndoHistory h;
    h.reset(with_mn(0.1));
    EXPECT_FALSE(h.can_undo());
    EXPECT_TRUE(h.commit(with_mn(0.2)));
    EXPECT_TRUE(h.commit(with_mn(0.3, 1)));
    EXPECT_EQ(mn_of(h.undo()), 0.2);
    EXPECT_EQ(mn_of(h.undo()), 0.1);
    EXPECT_FALSE(h.undo()) << "nothing before the first state";
    EXPECT_EQ(mn_of(h.redo()), 0.2);
    const auto last = h.redo();
    EXPECT_EQ(mn_of(last), 0.3);
    EXPECT_EQ(last->selected, 1) << "the selection comes back with its scene";
    EXPECT_FALSE(h.redo());
}

TEST(UndoHistory, ACommitAfterUndoDropsTheRedoStack) {
    UndoHistory h;
    h.reset(with_mn(0.1));
    h.commit(with_mn(0.2));
    h.undo();
    EXPECT_TRUE(h.can_redo());
    h.commit(with_mn(0.5));
    EXPECT_FALSE(h.can_redo());
    EXPECT_EQ(mn_of(h.undo()), 0.1);
}

TEST(UndoHistory, AnEditThatChangesNothingAddsNoEntry) {
    UndoHistory h;
    h.reset(with_mn(0.1));
    EXPECT_FALSE(h.commit(with_mn(0.1)));
    EXPECT_FALSE(h.commit(with_mn(0.1, 2))) << "a new selection alone is no edit";
    EXPECT_EQ(h.undo_count(), 0u);
}

TEST(UndoHistory, IsBoundedDroppingTheOldestEntries) {
    UndoHistory h(3);
    h.reset(with_mn(0.0));
    for (int i = 1; i <= 5; ++i) h.commit(with_mn(0.1 * i));
    EXPECT_EQ(h.undo_count(), 3u);
    h.undo();
    h.undo();
    EXPECT_DOUBLE_EQ(mn_of(h.undo()), 0.2) << "0.0 and 0.1 fell off the end";
    EXPECT_FALSE(h.can_undo());
}

TEST(UndoHistory, NothingIsCommittedBeforeAReset) {
    UndoHistory h;
    EXPECT_FALSE(h.commit(with_mn(0.3)));
    EXPECT_FALSE(h.undo());
}

TEST(EditGesture, ADragEndsOnceWhenTheButtonIsReleased) {
    EditGesture g(0.4);
    for (int f = 0; f < 10; ++f) {
        g.edited(f * 0.016, true);
        EXPECT_FALSE(g.ended(f * 0.016, true)) << "still dragging";
    }
    EXPECT_TRUE(g.ended(0.2, false)) << "a release ends it without waiting";
    EXPECT_FALSE(g.ended(0.3, false)) << "and only once";
}

TEST(EditGesture, WheelStepsCoalesceUntilAQuietSpell) {
    EditGesture g(0.4);
    g.edited(0.0, false);
    EXPECT_FALSE(g.ended(0.0, false));
    g.edited(0.2, false);
    EXPECT_FALSE(g.ended(0.5, false));
    EXPECT_TRUE(g.ended(0.61, false));
}

}  // namespace
}  // namespace vs::testing
