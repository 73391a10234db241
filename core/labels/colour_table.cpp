// 3D Slicer colour tables and FreeSurfer's colour LUT: "value name r g b a" per line.
#include "core/labels/table_readers.h"

namespace vs::labels {

LabelTable read_colour_table(const std::string& path, const std::vector<TableLine>& lines, FourthNumber fourth) {
    std::vector<NumberedEntry> entries;
    for (const TableLine& line : lines) {
        const auto& w = line.words;
        if (w.size() != 6)
            table_error(path, line.number,
                        "a colour table line has 6 fields (value name r g b a), this one has " + std::to_string(w.size()));
        LabelEntry e;
        e.value = label_value(path, line.number, w[0]);
        e.name = w[1];
        for (int c = 0; c < 3; ++c)
            e.colour[c] = float(integer_in(path, line.number, w[std::size_t(2 + c)], 0, 255, "colour component") / 255.0);
        const double a = integer_in(path, line.number, w[5], 0, 255, "alpha") / 255.0;
        e.opacity = float(fourth == FourthNumber::opacity ? a : 1.0 - a);
        entries.push_back({line.number, std::move(e)});
    }
    return numbered_table(path, std::move(entries));
}

}  // namespace vs::labels
