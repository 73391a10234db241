// load_label_table: recognises a table's format and hands it to that format's reader.
#include "core/labels/label_table_load.h"

#include <algorithm>
#include <filesystem>
#include <cctype>

#include "core/labels/label_volume.h"
#include "core/labels/table_readers.h"

namespace vs {

namespace {

using labels::FourthNumber;
using labels::TableLine;

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                      [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

// The file beside `path` with its last extension replaced by `extension`, if it exists.
std::string sibling(const std::string& path, const std::string& extension) {
    std::filesystem::path p(path);
    p.replace_extension(extension);
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec) ? p.string() : std::string();
}

LabelTable mricron_table(const std::string& names_path, const std::string& lut_path) {
    LabelTable names;
    if (!names_path.empty()) {
        names = labels::read_mricron_names(names_path,
                                           labels::table_lines(names_path, labels::read_table_text(names_path)));
    } else {
        std::vector<LabelEntry> unnamed;
        for (int v = 1; v < 256; ++v) unnamed.push_back({std::uint16_t(v), "label " + std::to_string(v)});
        names = LabelTable(std::move(unnamed));
    }
    if (lut_path.empty()) return names;
    const auto colours = labels::read_mricron_lut(lut_path);
    std::vector<LabelEntry> entries = names.entries();
    for (LabelEntry& e : entries)
        if (e.value < 256) e.colour = colours[e.value];
    return LabelTable(std::move(entries));
}

bool says_freesurfer(const std::string& path, const std::string& text, const std::vector<TableLine>& lines) {
    if (std::filesystem::path(path).filename().string().find("FreeSurferColorLUT") != std::string::npos) return true;
    for (const std::string& comment : labels::table_comments(text))
        if (comment.find("FreeSurferColorLUT") != std::string::npos || comment.rfind("#No. Label Name", 0) == 0)
            return true;
    return !lines.empty() && std::all_of(lines.begin(), lines.end(), [](const TableLine& line) {
        return line.words.size() == 6 && line.words[5] == "0";
    });
}

LabelTable text_table(const std::string& path, int layer, LabelTableFormat& format) {
    const std::string text = labels::read_table_text(path);
    if (text.rfind("NRRD", 0) == 0) {  // a .seg.nrrd under another name
        format = LabelTableFormat::segmentation;
        return labels::read_segment_table(path, layer);
    }
    const std::vector<TableLine> lines = labels::table_lines(path, text);
    if (lines.empty()) throw LabelError(path + ": the table holds no labels (only comments or blank lines)");
    // The first line decides; every reader then checks each line has its shape.
    const TableLine& first = lines.front();
    if (first.words.size() == 8 && first.last_quoted) {
        format = LabelTableFormat::itksnap;
        return labels::read_itksnap_table(path, lines);
    }
    if (first.words.size() == 6) {
        const bool freesurfer = says_freesurfer(path, text, lines);
        format = freesurfer ? LabelTableFormat::freesurfer : LabelTableFormat::slicer;
        return labels::read_colour_table(path, lines, freesurfer ? FourthNumber::transparency : FourthNumber::opacity);
    }
    if (first.words.size() == 2 || first.words.size() == 3) {
        format = LabelTableFormat::mricron;
        return mricron_table(path, sibling(path, ".lut"));
    }
    labels::table_error(path, first.number,
                        "not a label table line: expected ITK-SNAP's 8 fields (IDX R G B A VIS MSH \"LABEL\"), "
                        "\"value name r g b a\" (3D Slicer, FreeSurfer) or \"index name\" (MRIcron); it has " +
                            std::to_string(first.words.size()));
}

}  // namespace

const char* label_table_format_name(LabelTableFormat format) {
    switch (format) {
        case LabelTableFormat::itksnap: return "an ITK-SNAP label description";
        case LabelTableFormat::slicer: return "a 3D Slicer colour table";
        case LabelTableFormat::freesurfer: return "a FreeSurfer colour LUT";
        case LabelTableFormat::mricron: return "an MRIcron atlas table";
        case LabelTableFormat::segmentation: return "a 3D Slicer segmentation's header";
    }
    return "?";
}

LabelTable load_label_table(const std::string& path, int layer, LabelTableFormat* format_out) {
    LabelTableFormat format = LabelTableFormat::slicer;
    LabelTable table;
    if (ends_with(path, ".nrrd") || ends_with(path, ".nhdr")) {
        format = LabelTableFormat::segmentation;
        table = labels::read_segment_table(path, layer);
    } else if (ends_with(path, ".lut")) {
        format = LabelTableFormat::mricron;
        table = mricron_table(sibling(path, ".txt"), path);
    } else {
        table = text_table(path, layer, format);
    }
    table.add_note(std::filesystem::path(path).filename().string() + " was read as " +
                   label_table_format_name(format) + ": " + std::to_string(table.size()) + " labels.");
    if (format_out) *format_out = format;
    return table;
}

}  // namespace vs
