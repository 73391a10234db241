// libFuzzer harness for scene files, sequence files and --set overrides (VSEEDS_FUZZ_FORMAT
// "scene", "sequence" or "set"): only a clean refusal may come out.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scene_fuzz_target.h"

#ifndef VSEEDS_FUZZ_FORMAT
#error "build with -DVSEEDS_FUZZ_FORMAT=\"scene\" (or sequence, set)"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vs::fuzz::feed_scene_text(VSEEDS_FUZZ_FORMAT, std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
