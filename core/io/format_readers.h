// The per-format readers load_volume() dispatches to; each lives in its own <format>_reader.cpp.
#pragma once

#include <string>

#include "core/io/load_volume.h"
#include "core/io/loader_support.h"

namespace vs::io {

VolumePtr read_nrrd(const LoadContext& ctx);          // .nrrd, .nhdr (teem)
VolumePtr read_nifti(const LoadContext& ctx);         // .nii, .nii.gz, .hdr/.img (nifticlib)
VolumePtr read_metaimage(const LoadContext& ctx);     // .mha, .mhd (own parser + zlib)
VolumePtr read_dicom(const LoadContext& ctx);         // a DICOM file or a folder series (GDCM)
VolumePtr read_image_stack(const LoadContext& ctx);   // multi-page TIFF or numbered images (OIIO)
VolumePtr read_raw_by_name(const LoadContext& ctx);   // name_XxYxZ_type.raw
VolumePtr read_raw(const LoadContext& ctx, const RawLayout& layout);

// True if the folder holds at least one file that looks like DICOM (decides folder format).
bool folder_has_dicom(const std::string& folder);

}  // namespace vs::io
