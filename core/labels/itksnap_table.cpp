// ITK-SNAP label description files: "IDX R G B A VIS MSH "LABEL"" per line.
#include "core/labels/table_readers.h"

namespace vs::labels {

LabelTable read_itksnap_table(const std::string& path, const std::vector<TableLine>& lines) {
    std::vector<NumberedEntry> entries;
    for (const TableLine& line : lines) {
        const auto& w = line.words;
        if (w.size() != 8 || !line.last_quoted)
            table_error(path, line.number,
                        "an ITK-SNAP label line has 8 fields (IDX R G B A VIS MSH \"LABEL\"), this one has " +
                            std::to_string(w.size()) + (line.last_quoted ? "" : " and no quoted label"));
        LabelEntry e;
        e.value = label_value(path, line.number, w[0]);
        for (int c = 0; c < 3; ++c)
            e.colour[c] = float(integer_in(path, line.number, w[std::size_t(1 + c)], 0, 255, "colour component") / 255.0);
        e.opacity = float(number_in(path, line.number, w[4], 0.0, 1.0, "opacity"));
        e.visible = integer_in(path, line.number, w[5], 0, 1, "visibility") == 1;
        integer_in(path, line.number, w[6], 0, 1, "mesh visibility");
        e.name = w[7];
        entries.push_back({line.number, std::move(e)});
    }
    return numbered_table(path, std::move(entries));
}

}  // namespace vs::labels
