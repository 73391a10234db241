// 3D Slicer's .seg.nrrd segments as a label table: one layer's, or every layer's at their merged labels.
#include "core/labels/table_readers.h"

#include "core/labels/label_volume.h"
#include "core/labels/segment_layout.h"

namespace vs::labels {

LabelTable read_segment_table(const std::string& path, int layer) {
    const SegmentLayout layout = read_segment_layout(path);
    if (layout.segments.empty())
        throw LabelError(path + ": the header names no segments (no Segment0_Name key): not a 3D Slicer .seg.nrrd");
    const bool merged = layer == kMergedLayers;
    std::vector<LabelEntry> entries;
    int other_layers = 0, implied_values = 0;
    for (const Segment& s : layout.segments) {
        if (!merged && s.layer != layer) {
            ++other_layers;
            continue;
        }
        LabelEntry e;
        e.name = s.name;
        e.value = merged ? s.merged : s.value;
        e.colour = s.colour ? *s.colour : generated_label_colour(e.value);
        implied_values += s.value_implied ? 1 : 0;
        entries.push_back(std::move(e));
    }
    LabelTable table(std::move(entries));
    if (other_layers > 0)
        table.add_note(std::to_string(other_layers) + " segment" + (other_layers == 1 ? " lies" : "s lie") +
                       " on other layers than layer " + std::to_string(layer) + ", which is the one read.");
    if (implied_values > 0)
        table.add_note("The header states no Segment<N>_LabelValue: each segment is its layer's 1s.");
    return table;
}

}  // namespace vs::labels
