// The passes a frame runs, one per path: each draws into an image and counts into the frame.
#pragma once

#include <vector>

#include "core/cache/cache_keys.h"
#include "core/render/frame.h"

namespace vs {

// The reference mode: every pixel sampled and composited in double, never progressive.
void reference_pass(Frame& f, Image& image, RenderStats& st);

// Fresh without the cache: early termination and empty-space skipping.
void uncached_pass(Frame& f, Image& image, RenderStats& st);

// Fresh, filling the sample cache under `key` (within the scene's budget: every pixel, only
// the base level, or none) and compositing each pixel from what it stored.
void fill_pass(Frame& f, Image& image, RenderStats& st, const SampleKey& key);

// Every pixel composited again from the complete sample cache.
void recomposite_pass(Frame& f, Image& image, RenderStats& st);

// Only the pixels whose rays meet a seed that differs between `last_seeds` and the scene's,
// composited over the last image `last` in place.
void overlay_pass(Frame& f, Image& last, const std::vector<Seed>& last_seeds, RenderStats& st);

}  // namespace vs
