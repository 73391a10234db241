// load_volume(): picks the reader from the path's extension (or its first bytes) and runs it.
#include "core/io/load_volume.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "core/util/path_status.h"
#include "core/io/file_bytes.h"
#include "core/io/format_readers.h"
#include "core/volume/volume_box.h"

namespace vs {

namespace {

using Reader = VolumePtr (*)(const io::LoadContext&);

std::string lower_case(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

Reader reader_by_extension(const std::string& path) {
    const std::string name = lower_case(io::display_name(path));
    static const struct {
        const char* suffix;
        Reader reader;
    } kSuffixes[] = {
        {".nrrd", io::read_nrrd},       {".nhdr", io::read_nrrd},
        {".nii", io::read_nifti},       {".nii.gz", io::read_nifti},
        {".hdr", io::read_nifti},       {".img", io::read_nifti},
        {".img.gz", io::read_nifti},    {".mha", io::read_metaimage},
        {".mhd", io::read_metaimage},   {".dcm", io::read_dicom},
        {".tif", io::read_image_stack}, {".tiff", io::read_image_stack},
        {".raw", io::read_raw_by_name},
    };
    for (const auto& entry : kSuffixes)
        if (name.ends_with(entry.suffix)) return entry.reader;
    return nullptr;
}

// For files whose extension says nothing: the formats' magic numbers.
Reader reader_by_contents(const std::string& path) {
    const std::string bytes = io::file_head(path, 352);
    const char* head = bytes.data();
    const std::size_t got = bytes.size();
    if (got >= 4 && std::memcmp(head, "NRRD", 4) == 0) return io::read_nrrd;
    if (got >= 348 && (std::memcmp(head + 344, "n+1", 4) == 0)) return io::read_nifti;
    if (got >= 8 && (std::memcmp(head + 4, "n+2", 4) == 0)) return io::read_nifti;
    if (got >= 132 && std::memcmp(head + 128, "DICM", 4) == 0) return io::read_dicom;
    if (got >= 4 && (std::memcmp(head, "II*\0", 4) == 0 || std::memcmp(head, "MM\0*", 4) == 0))
        return io::read_image_stack;
    return nullptr;
}

VolumePtr load_volume_unguarded(const io::LoadContext& ctx, const std::string& path,
                               const LoadOptions& options) {
    ctx.progress(0.0);
    if (const auto reason = unreachable_reason(path)) ctx.fail(is_missing(*reason) ? "no such file or folder" : *reason);
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);

    VolumePtr volume;
    if (options.raw) {
        volume = io::read_raw(ctx, *options.raw);
    } else if (std::filesystem::is_directory(status)) {
        volume = io::folder_has_dicom(path) ? io::read_dicom(ctx) : io::read_image_stack(ctx);
    } else {
        // A volume is a regular file with bytes in it. A device or a FIFO may block a read or
        // never end, and the kernel's pseudo-files call themselves regular with 0 bytes while a
        // read of one (/proc/kmsg) waits for the kernel: none reaches a reader or the sniffing.
        if (io::regular_file_size(ctx, path) == 0) ctx.fail("the file is empty (0 bytes)");
        Reader reader = reader_by_extension(path);
        if (!reader) reader = reader_by_contents(path);
        if (!reader)
            ctx.fail("unrecognised volume format (expected .nrrd .nhdr .nii[.gz] .hdr/.img .mha "
                     ".mhd .dcm .tif[f] name_XxYxZ_type.raw, a DICOM or image folder, or an "
                     "explicit raw layout)");
        volume = reader(ctx);
    }
    if (options.box_of && !ctx.box()) {
        // The reader could not read a box of this layout (core/io/README.md, "Loading a box"):
        // it read the whole grid, and the box is copied out.
        const GridBox box = options.box_of(volume->dims());
        try {
            volume = copy_box(*volume, box);
        } catch (const std::invalid_argument& e) {
            ctx.fail(e.what());
        }
    }
    ctx.progress(1.0);
    return volume;
}

}  // namespace

VolumePtr load_volume(const std::string& path, const LoadOptions& options) {
    const io::LoadContext ctx(path, options);
    // Libraries may throw their own exceptions (GDCM, OIIO, std::bad_alloc); callers get only
    // VolumeLoadError, always naming the file.
    try {
        return load_volume_unguarded(ctx, path, options);
    } catch (const VolumeLoadError&) {
        throw;
    } catch (const std::bad_alloc&) {
        ctx.fail("not enough memory to load this volume");
    } catch (const std::exception& e) {
        ctx.fail(e.what());
    }
}

}  // namespace vs
