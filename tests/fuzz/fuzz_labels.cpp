// libFuzzer harness for the label table readers and 3D Slicer segmentations (VSEEDS_FUZZ_FORMAT
// "table" or "seg"): only a LabelError may come out.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_scratch.h"
#include "label_fuzz_target.h"

#ifndef VSEEDS_FUZZ_FORMAT
#error "build with -DVSEEDS_FUZZ_FORMAT=\"table\" (or seg)"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vs::fuzz::feed_label_file(VSEEDS_FUZZ_FORMAT, std::string_view(reinterpret_cast<const char*>(data), size),
                              vs::fuzz::scratch_input_stem());
    return 0;
}
