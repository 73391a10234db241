// The headers' statements about their values, format by format.
#include "core/io/value_statements.h"

#include <cctype>
#include <sstream>

namespace vs::io {
namespace {

std::string lowercase(std::string text) {
    for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == ' ' || text.back() == '\0')) text.pop_back();
    return text;
}

bool names_hounsfield(const std::string& unit) {
    const std::string u = lowercase(trimmed(unit));
    return u == "hu" || u == "hounsfield" || u == "hounsfield units";
}

}  // namespace

ValueCalibration dicom_calibration(const DicomValueTags& t) {
    std::ostringstream s;
    s << "DICOM";
    if (t.has_rescale) s << " RescaleIntercept " << t.intercept << ", RescaleSlope " << t.slope << ",";
    if (!t.rescale_type.empty()) s << " RescaleType " << t.rescale_type << ",";
    s << " Modality " << (t.modality.empty() ? "not stated" : t.modality);
    const std::string statement = s.str();
    const std::string type = lowercase(trimmed(t.rescale_type));
    if (type == "hu") return {StatedUnits::hounsfield, statement};
    if (!type.empty() && type != "us") return {StatedUnits::other, statement};
    if (!t.has_rescale) return {};
    if (t.modality == "CT") return {StatedUnits::hounsfield, statement};
    if (!t.modality.empty()) return {StatedUnits::other, statement};
    return {StatedUnits::rescaled, statement};
}

ValueCalibration nifti_calibration(const std::string& intent_name, int intent_code, bool scaled, double slope,
                                   double intercept) {
    const std::string name = trimmed(intent_name);
    std::ostringstream s;
    s << "NIfTI";
    const char* sep = " ";
    if (scaled) {
        s << sep << "scl_slope " << slope << ", scl_inter " << intercept;
        sep = ", ";
    }
    if (!name.empty()) {
        s << sep << "intent_name \"" << name << "\"";
        sep = ", ";
    }
    if (intent_code != 0) s << sep << "intent_code " << intent_code;
    if (names_hounsfield(name)) return {StatedUnits::hounsfield, s.str()};
    if (intent_code != 0) return {StatedUnits::other, s.str()};
    if (scaled) return {StatedUnits::rescaled, s.str()};
    return {};
}

ValueCalibration nrrd_calibration(const std::string& sample_units,
                                  const std::vector<std::pair<std::string, std::string>>& key_values) {
    std::string field = "sample units", unit = trimmed(sample_units);
    for (const auto& [key, value] : key_values) {
        if (!unit.empty()) break;
        const std::string k = lowercase(key);
        if (k == "units" || k == "sample units" || k == "sample_units" || k == "value units" || k == "value_units") {
            field = k;
            unit = trimmed(value);
        }
    }
    if (unit.empty()) return {};
    return {names_hounsfield(unit) ? StatedUnits::hounsfield : StatedUnits::other, "NRRD " + field + ": " + unit};
}

}  // namespace vs::io
