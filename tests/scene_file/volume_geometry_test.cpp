// Scene keys volume.spacing / volume.origin / volume.orientation: they override the file's
// geometry with a note, and survive a session (scene file) round trip; with them the file's own
// geometry comes back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/scene/scene_validation.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/view/camera.h"
#include "core/view/standard_views.h"

namespace vs {
namespace {

// A NRRD with its own spacing, origin and directions (LPS), in a fresh folder.
std::string write_oriented_nrrd(const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    const std::string path = (folder / "v.nhdr").string();
    std::ofstream(path) << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 3 2\n"
                           "space: left-posterior-superior\n"
                           "space directions: (0,2,0) (-1,0,0) (0,0,3)\nspace origin: (4,5,6)\n"
                           "encoding: ascii\n\n0 1 2 3 4 5 6 7 8 9 10 11\n";
    return path;
}

std::filesystem::path temp_folder(const char* name) {
    return std::filesystem::temp_directory_path() / (std::string("vseeds_geometry_") + name + "_" +
                                                     std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
}

TEST(VolumeGeometryKeys, OverrideTheFilesSpacingAndOriginWithANote) {
    const auto folder = temp_folder("override");
    Scene s;
    s.volume.path = write_oriented_nrrd(folder);
    const VolumePtr stored = load_scene_volume(s);
    EXPECT_EQ(stored->spacing(), glm::dvec3(2, 1, 3));
    EXPECT_EQ(stored->physical_space().origin, glm::dvec3(4, 5, 6));

    s.volume.spacing = glm::dvec3(0.5, 0.25, 4);
    s.volume.origin = glm::dvec3(-1, -2, -3);
    const VolumePtr overridden = load_scene_volume(s);
    const Volume& v = *overridden;
    const std::vector<std::string>& notes = v.notes();
    EXPECT_EQ(v.spacing(), glm::dvec3(0.5, 0.25, 4));
    EXPECT_EQ(v.physical_space().origin, glm::dvec3(-1, -2, -3));
    // The directions stay the file's; the world box follows the new spacing and origin.
    EXPECT_EQ(v.physical_space().directions[0], glm::dvec3(0, 1, 0));
    const Box box = world_box(v);
    EXPECT_DOUBLE_EQ(box.lo.x, -1 - 0.25 * 2);  // j runs along -x over 2 steps of 0.25
    EXPECT_DOUBLE_EQ(box.hi.y, -2 + 0.5);
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_NE(notes[0].find("volume.spacing"), std::string::npos) << notes[0];
    EXPECT_NE(notes[0].find("overrides the stored [2, 1, 3]"), std::string::npos) << notes[0];
    EXPECT_NE(notes[1].find("volume.origin"), std::string::npos) << notes[1];
    std::filesystem::remove_all(folder);
}

TEST(VolumeGeometryKeys, ApplyToPhantomsToo) {
    Scene s;
    s.volume.phantom = "sphere";
    s.volume.size = glm::ivec3(8, 8, 8);
    s.volume.spacing = glm::dvec3(2, 2, 2);
    s.volume.origin = glm::dvec3(10, 0, 0);
    const VolumePtr v = load_scene_volume(s);
    EXPECT_EQ(v->spacing(), glm::dvec3(2, 2, 2));
    EXPECT_EQ(world_box(*v).lo, glm::dvec3(10, 0, 0));
    EXPECT_EQ(world_box(*v).hi, glm::dvec3(24, 14, 14));
}

TEST(VolumeGeometryKeys, SessionRoundTripKeepsOverridesAndTheFileGivesTheRest) {
    const auto folder = temp_folder("session");
    Scene s;
    s.volume.path = write_oriented_nrrd(folder);
    s.volume.origin = glm::dvec3(7, 8, 9);
    const std::string session = (folder / "session.json").string();
    save_scene_file(s, session);
    Scene back = load_scene_file(session);
    EXPECT_EQ(back.volume.origin, s.volume.origin);
    EXPECT_FALSE(back.volume.spacing.has_value());
    const VolumePtr v = load_scene_volume(back);
    const PhysicalSpace& space = v->physical_space();
    EXPECT_EQ(space.origin, glm::dvec3(7, 8, 9));
    EXPECT_EQ(space.directions[1], glm::dvec3(-1, 0, 0));  // from the file, not the session
    EXPECT_EQ(v->spacing(), glm::dvec3(2, 1, 3));
    std::filesystem::remove_all(folder);
}

TEST(VolumeGeometryKeys, SetFromTheCommandLineSyntax) {
    nlohmann::json j = scene_to_json(default_scene());
    apply_override(j, "volume.spacing=[1,1,2.5]");
    apply_override(j, "volume.origin=[-90,-120,40]");
    const Scene s = scene_from_json(j);
    EXPECT_EQ(s.volume.spacing, glm::dvec3(1, 1, 2.5));
    EXPECT_EQ(s.volume.origin, glm::dvec3(-90, -120, 40));
    nlohmann::json bad = scene_to_json(default_scene());
    apply_override(bad, "volume.spacing=[1,0,1]");
    EXPECT_THROW(validate_scene(scene_from_json(bad)), SceneError);
}

// A file that states no orientation (spacings only) and stores its slices from the top down,
// like the CT head: volume.orientation "LPI" names that, and the volume then opens upright.
TEST(VolumeGeometryKeys, OrientationOverridesAFileThatStatesNone) {
    const auto folder = temp_folder("orientation");
    std::filesystem::create_directories(folder);
    Scene s;
    s.volume.path = (folder / "top_down.nhdr").string();
    // Voxel (0, 0, 0) is the bright one: the top of the object, if slices run downward.
    std::ofstream(s.volume.path) << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 3\nspacings: 1 1 2\n"
                                    "encoding: ascii\n\n9 0 0 0 0 0 0 0 0 0 0 0\n";
    const VolumePtr stored = load_scene_volume(s);
    EXPECT_FALSE(stored->physical_space().anatomical);
    EXPECT_TRUE(stored->notes().empty());

    s.volume.orientation = "LPI";
    validate_scene(s);
    const VolumePtr upright = load_scene_volume(s);
    const Volume& v = *upright;
    EXPECT_TRUE(v.physical_space().anatomical);
    EXPECT_EQ(orientation_code(v.physical_space()), "LPI");
    EXPECT_EQ(v.physical_space().directions[2], glm::dvec3(0, 0, -1));
    ASSERT_EQ(v.notes().size(), 1u);
    EXPECT_NE(v.notes()[0].find("volume.orientation LPI overrides the stored LPS (assumed"), std::string::npos)
        << v.notes()[0];
    // The bright voxel is now the highest point of the world box, and the default view looks at
    // it from the front with superior up.
    const glm::dvec3 bright = v.physical_space().world_from_grid(glm::dvec3(0.0));
    EXPECT_DOUBLE_EQ(bright.z, world_box(v).hi.z);
    const CameraSettings view = default_view(v, 1.0);
    EXPECT_EQ(view.up, glm::dvec3(0, 0, 1));

    // Round trip through a session file.
    const std::string session = (folder / "session.json").string();
    save_scene_file(s, session);
    EXPECT_EQ(load_scene_file(session).volume.orientation, "LPI");
    std::filesystem::remove_all(folder);
}

TEST(VolumeGeometryKeys, BadOrientationCodesAreRefusedByName) {
    for (const char* code : {"LPX", "LLS", "ARR", "LP", "LPSI"}) {
        SCOPED_TRACE(code);
        Scene s = default_scene();
        s.volume.orientation = code;
        try {
            validate_scene(s);
            ADD_FAILURE() << "accepted";
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find("volume.orientation"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace vs
