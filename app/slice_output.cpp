// Samples and colours the seed's slice plane on the CPU, for figures and scripted checks.
#include "slice_output.h"

#include <cmath>

#include "core/view/camera.h"
#include "core/view/slice.h"
#include "core/maps/transfer_function.h"

namespace vs {

Image render_slice_view(const Scene& scene, const Volume& volume) {
    const Box box = world_box(volume);  // the plane, camera and seeds are all in world space
    const int w = scene.image.width, h = scene.image.height;
    const Camera camera = world_camera(scene.camera, w, h, volume);
    SlicePlane plane = default_slice_plane(camera, box);
    plane.centre = scene.matte.seeds.empty() ? box.centre() : scene.matte.seeds.front().position;
    plane.normal = scene.cut.normal;
    plane.u = camera.right();
    plane = orthonormalised(plane);
    plane.height = resolve_camera(scene.camera, box).height.value_or(plane.height);
    const SliceImage slice = sample_slice(volume, plane, w, h);
    const ValueRange range = volume.range();
    const ColourFunction colour(scene.colour_map, range);
    Image image(w, h, glm::vec3(scene.image.background));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            if (slice.inside[i] > 0.5f)
                image.at(x, y) = glm::vec3(colour(range.min + double(slice.value[i]) * range.span()));
        }
    // Each seed's circle where its sphere meets the plane, one pixel wide.
    const double pixel = plane.height / h;
    for (const Seed& seed : scene.matte.seeds) {
        const double r = sphere_slice_radius(plane, seed.position, seed.radius) / pixel;
        if (!(r > 0) || std::isinf(r)) continue;
        const glm::dvec2 c = slice_project(plane, seed.position, w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double d = std::hypot(x + 0.5 - c.x, y + 0.5 - c.y);
                if (std::abs(d - r) < 0.75 || d < 2.5) image.at(x, y) = glm::vec3(1.0f, 0.85f, 0.1f);
            }
    }
    return image;
}

}  // namespace vs
