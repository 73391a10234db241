// MRIcron's atlas tables: names in "index name [code]" text, colours in a binary 768-byte LUT.
#include "core/labels/table_readers.h"

#include <cstring>
#include <fstream>

#include "core/labels/label_volume.h"
#include "core/util/text_file.h"

namespace vs::labels {

LabelTable read_mricron_names(const std::string& path, const std::vector<TableLine>& lines) {
    std::vector<NumberedEntry> entries;
    for (const TableLine& line : lines) {
        const auto& w = line.words;
        if (w.size() != 2 && w.size() != 3)
            table_error(path, line.number,
                        "an MRIcron label line has 2 fields (index name) or 3 (index name code), this one has " +
                            std::to_string(w.size()));
        LabelEntry e;
        e.value = label_value(path, line.number, w[0]);
        e.name = w[1];
        if (w.size() == 3) integer_in(path, line.number, w[2], -2147483647, 2147483647, "code");
        e.colour = generated_label_colour(e.value);
        entries.push_back({line.number, std::move(e)});
    }
    return numbered_table(path, std::move(entries));
}

std::array<glm::vec3, 256> read_mricron_lut(const std::string& path) {
    // read_text_file only opens regular files (no FIFO can hang it); its text is the bytes.
    const TextFile file = read_text_file(path, std::uintmax_t(1) << 20);
    if (!file.text) throw LabelError(path + ": " + file.problem);
    const std::string& bytes = *file.text;
    std::size_t skip = 0;
    if (bytes.size() == 800 && bytes.compare(0, 4, "ICOL") == 0) skip = 32;
    else if (bytes.size() != 768)
        throw LabelError(path + ": an MRIcron colour table (.lut) has 768 bytes (256 reds, greens, blues), this "
                         "file has " + std::to_string(bytes.size()));
    std::array<glm::vec3, 256> colours{};
    for (std::size_t v = 0; v < 256; ++v)
        for (std::size_t c = 0; c < 3; ++c)
            colours[v][int(c)] = float(static_cast<unsigned char>(bytes[skip + c * 256 + v]) / 255.0);
    return colours;
}

}  // namespace vs::labels
