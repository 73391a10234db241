// The image plane module read tag by tag: ImagePositionPatient, ImageOrientationPatient, slice gaps, Modality.
#include "core/io/dicom_plane.h"

#include <gdcmReader.h>
#include <gdcmStringFilter.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace vs::io {

namespace {

// The numbers of a decimal-string value "a\b\c", or nothing unless there are `count` finite ones.
std::optional<std::vector<double>> finite_numbers(const std::string& text, std::size_t count) {
    std::vector<double> out;
    std::istringstream in(text);
    for (std::string word; std::getline(in, word, '\\');) {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || !std::isfinite(v)) return std::nullopt;
        out.push_back(v);
    }
    if (out.size() != count) return std::nullopt;
    return out;
}

glm::dvec3 unit(glm::dvec3 d) {
    const double n = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return n > 0 ? d / n : d;
}

}  // namespace

std::string dicom_tag_string(const gdcm::File& file, gdcm::Tag tag) {
    gdcm::StringFilter filter;
    filter.SetFile(file);
    std::string value = filter.ToString(tag);
    while (!value.empty() && (value.back() == ' ' || value.back() == '\0')) value.pop_back();
    return value;
}

// Whether the file says where its slice lies — ImagePositionPatient, or for enhanced
// multi-frame objects the per-frame functional groups GDCM takes the origin from (without
// either GDCM reports 0,0,0) — and without it the header's slice gap.
DicomPlaneTags read_plane_tags(const std::string& file) {
    const gdcm::Tag position(0x0020, 0x0032), between(0x0018, 0x0088), thickness(0x0018, 0x0050),
        per_frame(0x5200, 0x9230), orientation(0x0020, 0x0037), shared(0x5200, 0x9229), modality(0x0008, 0x0060),
        intercept(0x0028, 0x1052), slope(0x0028, 0x1053), rescale_type(0x0028, 0x1054);
    DicomPlaneTags tags;
    gdcm::Reader reader;
    reader.SetFileName(file.c_str());
    if (!reader.ReadSelectedTags({modality, intercept, slope, rescale_type, between, thickness, position, orientation,
                                  shared, per_frame}))
        return tags;
    const gdcm::File& f = reader.GetFile();
    const gdcm::DataSet& ds = f.GetDataSet();
    const auto present = [&](const gdcm::Tag& t) { return ds.FindDataElement(t) && !ds.GetDataElement(t).IsEmpty(); };
    tags.modality = dicom_tag_string(f, modality);
    tags.has_rescale = present(intercept) || present(slope);
    tags.rescale_type = dicom_tag_string(f, rescale_type);
    tags.has_orientation = present(orientation) || present(shared) || present(per_frame);
    tags.has_position = present(position) || present(per_frame);
    if (present(orientation))
        if (const auto v = finite_numbers(dicom_tag_string(f, orientation), 6)) {
            tags.row = unit({(*v)[0], (*v)[1], (*v)[2]});
            tags.column = unit({(*v)[3], (*v)[4], (*v)[5]});
        }
    if (present(position)) {
        const std::string text = dicom_tag_string(f, position);
        if (!finite_numbers(text, 3)) tags.bad_position = text;
    }
    if (tags.has_position) return tags;
    for (const gdcm::Tag& tag : {between, thickness}) {
        const double gap = std::strtod(dicom_tag_string(f, tag).c_str(), nullptr);
        if (std::isfinite(gap) && gap > 0) {
            tags.slice_gap = gap;
            break;
        }
    }
    return tags;
}

}  // namespace vs::io
