// The label table formats, one reader each; load_label_table (label_table_load.h) chooses among them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/labels/label_table.h"
#include "core/labels/table_text.h"

namespace vs::labels {

// ITK-SNAP's label description file: "IDX R G B A VIS MSH \"LABEL\"", R, G, B in 0..255, A the
// opacity in 0..1, VIS and MSH 0 or 1 (the mesh flag is not used).
LabelTable read_itksnap_table(const std::string& path, const std::vector<TableLine>& lines);

// "value name r g b a", r, g, b and a in 0..255: 3D Slicer's colour tables (.ctbl, .txt), where a
// is the opacity, and FreeSurfer's FreeSurferColorLUT.txt, where the fourth number is a
// transparency (FreeSurfer's own table has 0 everywhere, and its labels are drawn opaque).
enum class FourthNumber { opacity, transparency };
LabelTable read_colour_table(const std::string& path, const std::vector<TableLine>& lines, FourthNumber fourth);

// MRIcron's atlas names, "index name" with an optional integer code after the name (AAL's).
LabelTable read_mricron_names(const std::string& path, const std::vector<TableLine>& lines);
// MRIcron's binary colour table: 768 bytes, the 256 reds, then the greens, then the blues (an
// ImageJ LUT; 800 bytes with ImageJ's 32-byte "ICOL" header are read too).
std::array<glm::vec3, 256> read_mricron_lut(const std::string& path);

// 3D Slicer's .seg.nrrd: its segments in the header's Segment<N>_Name, _Color ("r g b" in 0..1),
// _LabelValue and _Layer keys: the segments of `layer`, with a note naming how many others there
// are, or with kMergedLayers (segment_layout.h) every segment at its label in the merged map.
LabelTable read_segment_table(const std::string& path, int layer);

}  // namespace vs::labels
