// A volume rendered as k-d parts and composited front to back equals the single-process render, on every path.
#include <gtest/gtest.h>

#include <vector>

#include "core/march/gradient_slices.h"
#include "core/march/render_setup.h"
#include "core/parallel/part_order.h"
#include "core/parallel/partial_images.h"
#include "core/parallel/volume_parts.h"
#include "core/render/renderer.h"
#include "core/scene/scene_validation.h"
#include "core/volume/grid_split.h"
#include "test_support.h"

namespace vs {
namespace {

using testing::small_head_scene;

constexpr double kTolerance = 1.0 / 255.0;

// One process per part, each with its own caches, as the ranks of an MPI run hold them.
class PartRenderers {
public:
    PartRenderers(const VolumePtr& whole, int parts, int ghost = 4) : split_(split_grid(whole->dims(), parts)) {
        for (int p = 0; p < parts; ++p) {
            volumes_.push_back(extract_part(*whole, split_, p, ghost));
            caches_.push_back(std::make_unique<RenderCaches>());
        }
    }
    // Every part's partial image composited in the scene's visibility order, over the background;
    // `paths` gets each part's path.
    Image render(const Scene& scene, std::vector<RenderPath>* paths = nullptr) {
        CancelToken never;
        std::vector<Image> partial;
        for (std::size_t p = 0; p < volumes_.size(); ++p) {
            RenderResult r = vs::render(scene, volumes_[p], *caches_[p], never);
            EXPECT_TRUE(r.image.partial());
            if (paths) paths->push_back(r.stats.path);
            partial.push_back(std::move(r.image));
        }
        Image sum = empty_partial(scene.image.width, scene.image.height);
        for (int p : scene_visibility_order(split_, scene, volumes_[0])) composite_behind(sum, partial[std::size_t(p)]);
        return over_background(sum, glm::vec3(scene.image.background));
    }
    const VolumePtr& part(int p) const { return volumes_[std::size_t(p)]; }

private:
    GridSplit split_;
    std::vector<VolumePtr> volumes_;
    std::vector<std::unique_ptr<RenderCaches>> caches_;
};

void expect_close(const Image& parts, const Image& single, const char* what) {
    const ImageError e = compare_images(parts, single);
    EXPECT_LE(e.max_abs, kTolerance) << what << " (rmse " << e.rmse << ")";
}

VolumePtr head() { return make_head_phantom({48, 44, 40}); }

Scene base_scene() {
    Scene s = small_head_scene(40);
    s.image.background = {0.2, 0.3, 0.4};
    return s;
}

// The scenes a part must render as the whole does: the variations that change where samples
// are, how segments are classified or what the ray ends at.
std::vector<std::pair<const char*, Scene>> scene_variants() {
    std::vector<std::pair<const char*, Scene>> v;
    v.push_back({"plain", base_scene()});
    Scene pre = base_scene();
    pre.sampling.preintegrated = true;
    v.push_back({"pre-integrated", pre});
    Scene coarse = base_scene();
    coarse.sampling.step = 1.7;
    v.push_back({"step 1.7", coarse});
    Scene bits8 = base_scene();
    bits8.sampling.value_bits = 8;
    v.push_back({"8-bit cache", bits8});
    Scene persp = base_scene();
    persp.camera.projection = Projection::perspective;
    persp.camera.distance = 20.0;  // the eye inside the volume
    v.push_back({"perspective, eye inside", persp});
    Scene seeds = base_scene();
    seeds.matte.enabled = true;
    seeds.matte.desaturate = true;
    seeds.matte.seeds = {{glm::dvec3(20, 22, 20), 9.0}, {glm::dvec3(30, 14, 24), 6.0}};
    seeds.cut.enabled = true;
    v.push_back({"seeds, cut, desaturation", seeds});
    Scene axis = base_scene();
    axis.camera.eye_dir = {0, 0, 1};  // rays along a split axis, sample midpoints on split planes
    axis.camera.up = {0, 1, 0};
    v.push_back({"axis-aligned", axis});
    Scene reference = base_scene();
    reference.render.reference = true;
    v.push_back({"reference", reference});
    return v;
}

TEST(PartsRender, EveryPartCountMatchesTheSingleProcessOnEveryScene) {
    const VolumePtr whole = head();
    for (const auto& [name, scene] : scene_variants()) {
        const Image single = render_once(scene, whole).image;
        for (int parts : {1, 2, 3, 4, 7}) {
            PartRenderers ranks(whole, parts);
            SCOPED_TRACE(std::string(name) + ", parts " + std::to_string(parts));
            expect_close(ranks.render(scene), single, name);
        }
    }
}

TEST(PartsRender, EditsTakeTheSamePathsAndStayExact) {
    const VolumePtr whole = head();
    Scene s = base_scene();
    s.matte.enabled = true;
    s.matte.seeds = {{glm::dvec3(20, 22, 20), 8.0}};
    PartRenderers ranks(whole, 4);
    RenderCaches single_caches;
    CancelToken never;
    auto step = [&](const Scene& scene, const char* what) {
        const RenderResult single = render(scene, whole, single_caches, never);
        std::vector<RenderPath> paths;
        const Image parts = ranks.render(scene, &paths);
        expect_close(parts, single.image, what);
        return std::make_pair(single.stats.path, paths);
    };
    step(s, "fresh");
    s.opacity_map.explicit_points()[2].alpha = 0.3;
    auto [path, paths] = step(s, "opacity edit");
    EXPECT_EQ(path, RenderPath::recomposite);
    for (RenderPath p : paths) EXPECT_EQ(p, RenderPath::recomposite);
    s.matte.seeds[0].position += glm::dvec3(2, 1, 0);
    std::tie(path, paths) = step(s, "seed move");
    EXPECT_EQ(path, RenderPath::overlay);
    // Each part goes its own way: the overlay where the seed's region meets its box, no work
    // (unchanged or an empty overlay) elsewhere.
    for (RenderPath p : paths) EXPECT_TRUE(p == RenderPath::overlay || p == RenderPath::unchanged);
    s.colour_map.explicit_keys()[1].rgb = {0.2, 0.8, 0.4};
    step(s, "colour edit");
    s.camera.eye_dir = glm::normalize(glm::dvec3(-0.5, 0.7, -0.2));
    step(s, "camera move");
    s.sampling.preintegrated = true;
    step(s, "pre-integration on");
}

TEST(PartsRender, ProgressiveLevelsOfPartsCompositeToTheSingleProcessLevels) {
    const VolumePtr whole = head();
    Scene s = base_scene();
    s.render.progressive = true;
    PartRenderers ranks(whole, 3);
    expect_close(ranks.render(s), render_once(s, whole).image, "progressive");
}

TEST(PartsRender, APartWithTooThinAGhostLayerForTheStepIsRefused) {
    const VolumePtr whole = head();
    PartRenderers ranks(whole, 2, 2);
    Scene s = base_scene();
    s.sampling.step = 2.5;
    RenderCaches caches;
    CancelToken never;
    try {
        render(s, ranks.part(0), caches, never);
        FAIL() << "a step wider than the ghost layer rendered";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("ghost layer"), std::string::npos) << e.what();
    }
}

TEST(PartsRender, EverySampleOfARayBelongsToExactlyOnePart) {
    const VolumePtr whole = head();
    const Scene s = base_scene();
    for (int parts : {2, 5, 8}) {
        const GridSplit split = split_grid(whole->dims(), parts);
        std::vector<VolumePtr> volumes;
        for (int p = 0; p < parts; ++p) volumes.push_back(extract_part(*whole, split, p, 4));
        const auto whole_setup = make_render_setup(s, whole);
        std::vector<std::unique_ptr<RenderSetup>> setups;
        for (const VolumePtr& v : volumes) setups.push_back(make_render_setup(s, v));
        for (int y = 0; y < s.image.height; y += 3)
            for (int x = 0; x < s.image.width; x += 3) {
                const Ray ray = whole_setup->camera.pixel_ray(x, y);
                const RayGeometry g = whole_setup->ray_geometry(ray);
                std::uint32_t owned = 0;
                for (const auto& setup : setups) {
                    const RayGeometry run = setup->ray_geometry(ray);
                    owned += run.n - (run.lead ? 1 : 0);
                }
                EXPECT_EQ(owned, g.n) << "pixel " << x << ", " << y << ", " << parts << " parts";
            }
    }
}

TEST(GridSplit, PartsTileTheGridAndAreOrderedFrontToBack) {
    const GridSplit split = split_grid({100, 60, 30}, 6);
    ASSERT_EQ(split.owned.size(), 6u);
    long long cells = 0;
    for (const GridBox& b : split.owned) cells += (long long)(b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z);
    EXPECT_EQ(cells, 99LL * 59 * 29);
    // Looking along +x, every part comes before the parts wholly behind it.
    const std::vector<int> order = visibility_order(split, {}, {1, 0.1, 0.1}, true);
    for (std::size_t i = 0; i < order.size(); ++i)
        for (std::size_t j = i + 1; j < order.size(); ++j) {
            const GridBox& front = split.owned[std::size_t(order[i])];
            const GridBox& back = split.owned[std::size_t(order[j])];
            EXPECT_FALSE(back.hi.x <= front.lo.x && back.lo.y < front.hi.y && back.hi.y > front.lo.y &&
                         back.lo.z < front.hi.z && back.hi.z > front.lo.z);
        }
    EXPECT_THROW(split_grid({3, 3, 3}, 64), std::invalid_argument);
    EXPECT_THROW(split_grid({30, 30, 30}, 0), std::invalid_argument);
}

// What each rank measures of its owned voxels, combined, is the whole grid's measure: the
// compact cells of every part quantise as the whole's do.
TEST(VolumePart, OwnedVoxelMeasuresCombineToTheWholeGridsCellMeasure) {
    for (const VolumePtr& whole : {head(), VolumePtr(make_marschner_lobb_phantom({33, 30, 27}))}) {
        const WholeCells expected = whole_cells(*whole);
        for (int parts : {2, 3, 5}) {
            const GridSplit split = split_grid(whole->dims(), parts);
            WholeCells combined{0.0f, 0.0f, true};
            for (int p = 0; p < parts; ++p) {
                auto part = std::const_pointer_cast<Volume>(extract_part(*whole, split, p, 3));
                VolumePart unmeasured = *part->part();
                unmeasured.cells = {};
                part->set_part(unmeasured);
                const CellMeasure c = measure_gradients(*part, GradientMethod::central);
                const CellMeasure s = measure_gradients(*part, GradientMethod::sobel);
                combined = combine_cells(combined, {c.max_gradient, s.max_gradient, c.integral && s.integral});
            }
            EXPECT_EQ(combined.max_central, expected.max_central) << parts << " parts";
            EXPECT_EQ(combined.max_sobel, expected.max_sobel) << parts << " parts";
            EXPECT_EQ(combined.integral, expected.integral) << parts << " parts";
        }
    }
}

TEST(VolumePart, ADescriptionThatDoesNotFitTheVolumeIsRefused) {
    const VolumePtr whole = head();
    const GridSplit split = split_grid(whole->dims(), 2);
    auto part = std::const_pointer_cast<Volume>(extract_part(*whole, split, 0, 3));
    VolumePart wrong = *part->part();
    wrong.whole_max = wrong.whole_min;  // a range that does not hold the part's values
    EXPECT_THROW(part->set_part(wrong), std::invalid_argument);
    wrong = *part->part();
    wrong.held.hi.x += 1;
    EXPECT_THROW(part->set_part(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace vs
