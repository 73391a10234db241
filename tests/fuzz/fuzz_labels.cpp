// libFuzzer harness for the label table readers and 3D Slicer segmentations (VSEEDS_FUZZ_FORMAT
// "table" or "seg"): only a LabelError may come out.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "label_fuzz_target.h"

#ifndef VSEEDS_FUZZ_FORMAT
#error "build with -DVSEEDS_FUZZ_FORMAT=\"table\" (or seg)"
#endif

namespace {

const std::string& input_stem() {
    static const std::string stem = [] {
        const auto dir = std::filesystem::temp_directory_path() / ("vseeds-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return (dir / "input").string();
    }();
    return stem;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vs::fuzz::feed_label_file(VSEEDS_FUZZ_FORMAT, std::string_view(reinterpret_cast<const char*>(data), size),
                              input_stem());
    return 0;
}
