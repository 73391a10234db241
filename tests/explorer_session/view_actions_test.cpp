// The explorer's GL-free view actions: reset view to the opened camera, standard views, slicer
// planes, the maps a new volume gets (never the previous volume's unless kept), the scale bar.
#include <gtest/gtest.h>

#include <variant>

#include "core/io/phantoms.h"
#include "core/scene_file/scene_volume.h"
#include "ui/session/scene_edits.h"
#include "ui/session/view_actions.h"

namespace vs::ui {
namespace {

// 16^3 of u8 MRI-like data: half background, half tissue.
std::shared_ptr<Volume> mri_like() {
    std::vector<float> v(16 * 16 * 16);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = i < v.size() / 2 ? 2.0f : 90.0f;
    return std::make_shared<Volume>(16, 16, 16, glm::dvec3(1.0), std::move(v), ScalarType::u8, "mri");
}

TEST(ViewActions, ResetViewReturnsToTheOpenedCameraNotAFixedDefault) {
    ExplorerState st;
    st.scene = default_scene();
    st.volume = make_head_phantom({16, 16, 16});
    st.scene.camera.eye_dir = {1, 0, 0};  // as a scene file might say
    st.opened_camera = st.scene.camera;
    show_standard_view(st, st.slicer, StandardView::superior);
    EXPECT_EQ(st.scene.camera.eye_dir, glm::dvec3(0, 0, 1));
    reset_to_opened_view(st, st.slicer);
    EXPECT_EQ(st.scene.camera, st.opened_camera);
    EXPECT_FALSE(st.slicer.placed);
}

TEST(ViewActions, ANewVolumeOpensOnTheDefaultViewWithItsOwnMaps) {
    Scene current = default_scene();
    current.camera.eye_dir = {0.3, 0.2, 0.9};
    std::string note;
    const Scene s = scene_for_new_volume(current, {Scene{}, mri_like()}, false, &note);
    EXPECT_EQ(s.camera.eye_dir, glm::dvec3(0, -1, 0));
    EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
    ASSERT_TRUE(std::holds_alternative<ColourPresetSource>(s.colour_map.source));
    EXPECT_EQ(std::get<ColourPresetSource>(s.colour_map.source).name, "mri-warm");
    EXPECT_NE(note.find("mri-warm"), std::string::npos);
}

TEST(ViewActions, KeepMapsKeepsThemOnlyWhenAsked) {
    Scene current = default_scene();
    current.colour_map.source = ColourPresetSource{"viridis"};
    current.opacity_map.source = OpacityPoints{{0, 0}, {50, 0.3}, {100, 0.5}};
    const Scene kept = scene_for_new_volume(current, {Scene{}, mri_like()}, true);
    EXPECT_EQ(std::get<ColourPresetSource>(kept.colour_map.source).name, "viridis");
    const Scene fresh = scene_for_new_volume(current, {Scene{}, mri_like()}, false);
    EXPECT_EQ(std::get<ColourPresetSource>(fresh.colour_map.source).name, "mri-warm");
}

TEST(ViewActions, ResetMapsRestoresTheChoiceOnOpen) {
    ExplorerState st;
    st.volume = mri_like();
    st.scene.colour_map.source = ColourPresetSource{"hot"};
    const std::string why = reset_maps(st);
    EXPECT_EQ(std::get<ColourPresetSource>(st.scene.colour_map.source).name, "mri-warm");
    EXPECT_FALSE(why.empty());
    EXPECT_TRUE(st.edited);
}

TEST(ViewActions, TheSlicerStartsAxialThroughTheCentre) {
    Scene s;
    const VolumePtr volume = mri_like();
    const SlicePlane p = slicer_plane(s, *volume, SlicerLook{}.orientation);
    EXPECT_EQ(p.normal, glm::dvec3(0, 0, 1));
    EXPECT_EQ(p.centre, world_box(*volume).centre());
    // "View" faces the render camera.
    s.camera.eye_dir = {1, 0, 0};
    EXPECT_NEAR(glm::dot(slicer_plane(s, *volume, SlicerOrientation::view).normal, glm::dvec3(-1, 0, 0)), 1.0, 1e-12);
}

TEST(ViewActions, TheShownOrientationComesFromThePlaneItself) {
    Scene s;
    s.camera.eye_dir = {1, 0, 0};  // the view faces along x: the sagittal plane is the view's too
    const VolumePtr volume = mri_like();
    const SlicePlane coronal = slicer_plane(s, *volume, SlicerOrientation::coronal);
    EXPECT_EQ(shown_orientation(s, *volume, coronal, SlicerOrientation::axial), SlicerOrientation::coronal)
        << "a coronal plane is coronal whatever was last chosen";
    SlicePlane pushed = coronal;
    pushed.centre += 3.0 * pushed.normal;
    pushed.normal = -pushed.normal;
    EXPECT_EQ(shown_orientation(s, *volume, pushed), SlicerOrientation::coronal) << "moved or seen from behind";
    const SlicePlane sagittal = slicer_plane(s, *volume, SlicerOrientation::sagittal);
    EXPECT_EQ(shown_orientation(s, *volume, sagittal), SlicerOrientation::sagittal);
    EXPECT_EQ(shown_orientation(s, *volume, sagittal, SlicerOrientation::view), SlicerOrientation::view);
    SlicePlane turned = coronal;
    turned.normal = glm::normalize(glm::dvec3(0.3, 1.0, 0.2));
    EXPECT_FALSE(shown_orientation(s, *volume, turned, SlicerOrientation::coronal)) << "a turned plane is none";
}

TEST(ScaleBar, RoundLengthsNotAboveTheLimit) {
    EXPECT_DOUBLE_EQ(scale_bar_length(73.0), 50.0);
    EXPECT_DOUBLE_EQ(scale_bar_length(50.0), 50.0);
    EXPECT_DOUBLE_EQ(scale_bar_length(49.0), 20.0);
    EXPECT_DOUBLE_EQ(scale_bar_length(1.5), 1.0);
    EXPECT_DOUBLE_EQ(scale_bar_length(0.3), 0.2);
    EXPECT_EQ(scale_bar_length(0.0), 0.0);
    EXPECT_EQ(scale_bar_length(-1.0), 0.0);
}

}  // namespace
}  // namespace vs::ui
