// Reading a label table file of any supported format, recognised from its name and contents.
#pragma once

#include <string>

#include "core/labels/label_table.h"
#include "core/labels/segment_layout.h"

namespace vs {

enum class LabelTableFormat { itksnap, slicer, freesurfer, mricron, segmentation };
const char* label_table_format_name(LabelTableFormat format);

// Reads `path` as whichever of these it is:
// - a NRRD (3D Slicer's .seg.nrrd): the header's segments of `layer`, by default every layer's
//   at its merged label (labels::SegmentLayout), as load_label_volume merges the map;
// - MRIcron's .lut (binary colours) with the names of the .txt beside it, or its .txt (index
//   name [code]) with the colours of the .lut beside it, where there is one;
// - ITK-SNAP's label description (8 fields, the last quoted);
// - "value name r g b a" lines: FreeSurfer's colour LUT when the file is named FreeSurferColorLUT,
//   its header says so ("FreeSurferColorLUT", "#No. Label Name") or every fourth number is 0
//   (FreeSurfer's transparency), else a 3D Slicer colour table (the fourth number an opacity).
// The format read goes into `format` when given, and a note into the table. Throws LabelError
// naming the file (and line) for an unreadable file, a line of none of these shapes, a wrong
// column count, numbers out of range or a value named twice.
LabelTable load_label_table(const std::string& path, int layer = labels::kMergedLayers,
                            LabelTableFormat* format = nullptr);

}  // namespace vs
