// The AAL atlas drawn with the Colin27 template (mricron-data): one region shown alone, and label edits as re-composites.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "core/render/renderer.h"
#include "core/scene_file/scene_labels.h"
#include "core/scene_file/scene_volume.h"

namespace vs {
namespace {

std::string real_file(const std::string& name) { return std::string(VSEEDS_REAL_DATA_DIR) + "/" + name; }

class AtlasRender : public ::testing::Test {
protected:
    void SetUp() override {
        for (const char* name : {"ch2.nii.gz", "aal.nii.gz", "aal.nii.txt", "aal.nii.lut"})
            if (!std::filesystem::exists(real_file(name)))
                GTEST_SKIP() << real_file(name) << " is absent: run tests/labels/fetch_atlas_data.sh "
                             << VSEEDS_REAL_DATA_DIR << " (it needs apt-get download mricron-data)";
        static const LoadedScene loaded = [] {
            Scene s;
            s.volume.path = real_file("ch2.nii.gz");
            s.labels.path = real_file("aal.nii.gz");
            return load_scene(s);
        }();
        loaded_ = &loaded;
        scene_ = loaded.scene;
        scene_.image.width = scene_.image.height = 64;
        scene_.camera.eye_dir = {0.3, 1.0, 0.4};  // from the front, a little above and to one side
        scene_.render.progressive = false;
        scene_.lighting.depth_cue = false;
        const ValueRange r = loaded.volume->range();
        // Translucent brain tissue: every region's voxels have some opacity.
        scene_.opacity_map.explicit_points() = {{r.min, 0.0}, {r.min + 0.2 * r.span(), 0.0}, {r.max, 0.08}};
        scene_.opacity_map.interpolation = OpacityInterpolation::linear;
        scene_.colour_map.explicit_keys() = {{r.min, {1, 1, 1}}, {r.max, {1, 1, 1}}};
    }
    RenderPolicy policy(const Scene& s) const {
        RenderPolicy p;
        p.labels = label_layer(loaded_->labels, s);
        return p;
    }
    RenderResult uncached(Scene s) const {
        s.render.cache = false;
        RenderCaches caches;
        CancelToken never;
        return render(s, loaded_->volume, caches, never, {}, policy(s));
    }
    // Every region hidden but `value`, and the unlabelled voxels too.
    Scene only(std::uint16_t value) const {
        Scene s = scene_;
        s.labels.unlabelled = UnlabelledDisplay::hide;
        for (std::uint16_t v : loaded_->labels->map.present())
            if (v != value) s.labels.items.push_back({v, {}, {}, {}, false});
        return s;
    }
    static int lit_pixels(const Image& im) {
        int n = 0;
        for (const glm::vec3& p : im.pixels) n += std::max({p.x, p.y, p.z}) > 0.02f ? 1 : 0;
        return n;
    }
    const LoadedScene* loaded_ = nullptr;
    Scene scene_;
};

// Precentral_L and Precentral_R lie in opposite hemispheres: shown alone, each lights pixels of
// its own, and hardly any both; together with the rest of the brain far more light up.
TEST_F(AtlasRender, ARegionShownAloneRendersThatRegionAlone) {
    ASSERT_NE(loaded_->labels, nullptr);
    ASSERT_EQ(loaded_->labels->map.present().size(), 116u);
    const Image left = uncached(only(1)).image, right = uncached(only(2)).image, all = uncached(scene_).image;
    const int l = lit_pixels(left), r = lit_pixels(right), a = lit_pixels(all);
    EXPECT_GT(l, 20);
    EXPECT_GT(r, 20);
    EXPECT_GT(a, 2 * (l + r));
    int both = 0;
    for (std::size_t i = 0; i < left.pixels.size(); ++i)
        both += std::max({left.pixels[i].x, left.pixels[i].y, left.pixels[i].z}) > 0.02f &&
                        std::max({right.pixels[i].x, right.pixels[i].y, right.pixels[i].z}) > 0.02f
                    ? 1
                    : 0;
    EXPECT_LT(both, (l + r) / 20) << "left " << l << " right " << r;
}

// Random label edits mixed with map and seed edits, on one set of caches: no label edit samples
// afresh (an edit that changes nothing is unchanged), and every image equals an uncached render
// of its scene within 1/255.
TEST_F(AtlasRender, RandomLabelEditsRecompositeAndMatchUncachedRenders) {
    std::mt19937 rng(7);
    const std::vector<std::uint16_t>& present = loaded_->labels->map.present();
    auto any_label = [&] { return present[std::uniform_int_distribution<std::size_t>(0, present.size() - 1)(rng)]; };
    auto unit = [&] { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); };
    Scene s = scene_;
    s.matte.enabled = true;
    s.matte.seeds = {Seed{loaded_->volume->physical_space().world_from_grid(glm::dvec3(90, 110, 90)), 40.0}};
    CancelToken never;
    RenderCaches caches;
    render(s, loaded_->volume, caches, never, {}, policy(s));
    for (int step = 0; step < 16; ++step) {
        const int kind = step % 8;
        bool label_edit = true;
        LabelItem item{any_label(), {}, {}, {}, {}};
        switch (kind) {
        case 0: item.visible = false; break;
        case 1: item.colour = glm::dvec3(unit(), unit(), unit()); break;
        case 2: item.opacity = unit(); break;
        case 3: s.labels.colour_mode = LabelColourMode(step % 3); break;
        case 4: s.labels.unlabelled = s.labels.unlabelled == UnlabelledDisplay::show ? UnlabelledDisplay::hide
                                                                                     : UnlabelledDisplay::show;
            break;
        case 5:  // a map edit, as the explorer mixes them in
            s.opacity_map.explicit_points()[2].alpha = 0.04 + 0.08 * unit();
            label_edit = false;
            break;
        case 6:  // the seed restricted to a label, then a cut that spares one
            s.matte.seeds[0].label = item.value;
            s.cut.enabled = true;
            s.cut.floor = 0.0;
            s.cut.keep_labels = {int(any_label())};
            label_edit = false;
            break;
        default: item.visible = true; break;
        }
        if (kind <= 2 || kind == 7) {
            auto it = std::find_if(s.labels.items.begin(), s.labels.items.end(),
                                   [&](const LabelItem& i) { return i.value == item.value; });
            if (it == s.labels.items.end()) {
                s.labels.items.push_back(item);
                std::sort(s.labels.items.begin(), s.labels.items.end(),
                          [](const LabelItem& a, const LabelItem& b) { return a.value < b.value; });
            } else {
                if (item.visible) it->visible = item.visible;
                if (item.colour) it->colour = item.colour;
                if (item.opacity) it->opacity = item.opacity;
            }
        }
        const RenderResult r = render(s, loaded_->volume, caches, never, {}, policy(s));
        if (label_edit) {
            EXPECT_TRUE(r.stats.path == RenderPath::recomposite || r.stats.path == RenderPath::unchanged)
                << "step " << step << ": " << to_string(r.stats.path);
        }
        EXPECT_LT(compare_images(r.image, uncached(s).image).max_abs, 1.0 / 255) << "step " << step;
    }
}

}  // namespace
}  // namespace vs
