// What the label table and segmentation fuzzers feed their input to, shared with the crash replay.
#pragma once

#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/labels/label_load.h"
#include "core/labels/label_table_load.h"

namespace vs::fuzz {

// `kind` is "table" (the input is a label table text file: ITK-SNAP, 3D Slicer, FreeSurfer or
// MRIcron names) or "seg" (a 3D Slicer .seg.nrrd, read as its table and as a label map onto a
// small scan). The input is written to `stem` + the kind's extension. A bad file must end in a
// LabelError; anything else escapes and the fuzzer reports it.
inline void feed_label_file(const std::string& kind, std::string_view bytes, const std::string& stem) {
    const std::string path = stem + (kind == "seg" ? ".seg.nrrd" : ".txt");
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), std::streamsize(bytes.size()));
    }
    try {
        (void)load_label_table(path);
        if (kind != "seg") return;
        // An 8 x 6 x 5 scan, unit spacing at the origin: grids of the file's size land as they
        // are, others are resampled onto it.
        std::vector<float> values(8 * 6 * 5, 1.0f);
        const Volume scan(8, 6, 5, glm::dvec3(1.0), std::move(values), ScalarType::f32, "scan");
        (void)load_label_volume(path, scan);
    } catch (const LabelError&) {
        // the expected answer to a bad file
    }
}

}  // namespace vs::fuzz
