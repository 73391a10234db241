// The colour and opacity maps a newly opened volume starts with, chosen by what its file states
// its values measure, else by its modality and histogram: Hounsfield presets for calibrated CT,
// CThead-unit presets for CT stored without rescale, and maps placed by the histogram for
// everything else (MRI, microscopy, phantoms).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/maps/map_settings.h"
#include "core/volume/volume.h"

namespace vs {

enum class ValueUnits {
    hounsfield,  // CT with the rescale applied: air at -1000, water at 0
    ct_stored,   // CT numbers stored from 0 (air) as in the CThead data: about HU + 1024
    relative,    // no fixed meaning: maps follow the histogram
};
const char* value_units_name(ValueUnits u);
// What to add to a Hounsfield value to get the data's own number: 0 for hounsfield, 1024 for
// ct_stored (air at 0, water at about 1024, as in the CThead presets); nullopt for relative.
std::optional<double> hounsfield_offset(ValueUnits u);

// How the units were decided: the user's setting, the file's statement, or a guess.
enum class UnitsBasis { corrected, stated, guessed };

struct UnitsDecision {
    ValueUnits units = ValueUnits::relative;
    UnitsBasis basis = UnitsBasis::guessed;
    std::string why;  // for the user: "HU, stated by the file (DICOM RescaleIntercept -1024, ...)"
};

// What the choice reads of a volume: its value range, what its file states (modality, source
// type, calibration) and, only when a guess needs it, its histogram of kStatsBins bins over the
// range. A data-parallel rank fills it from the reduced statistics of every rank's own voxels, so
// every rank chooses what one process would for the whole volume.
struct VolumeValues {
    ValueRange range;
    std::string modality;
    ScalarType source_type = ScalarType::f32;
    ValueCalibration calibration;
    std::function<std::vector<std::uint64_t>()> histogram;
};
VolumeValues volume_values(const Volume& volume);

// A setting other than automatic decides. Otherwise the file's statement (the volume's
// value_calibration()) does, whatever the value range: stated HU is hounsfield, stated other
// units are relative. Only a file that states nothing (or a rescale without a unit, which is
// hounsfield where the guess finds CT, since the rescale was applied) is guessed from its range:
// modality CT with air below -500, or (no modality) a range reaching -900 with a HU air peak
// (>= 1 % of voxels in -1100..-850) and bone above 300: hounsfield. Modality CT otherwise, or
// (no modality) integer data from about 0 to 1500..4095 whose histogram shows air at the bottom
// (>= 20 % of voxels within 300 of the minimum) and soft tissue 900..1200 above it (>= 2 %):
// ct_stored. Everything else: relative.
UnitsDecision decide_value_units(const VolumeValues& values, UnitsSetting setting = UnitsSetting::automatic);
UnitsDecision decide_value_units(const Volume& volume, UnitsSetting setting = UnitsSetting::automatic);
ValueUnits value_units(const Volume& volume, UnitsSetting setting = UnitsSetting::automatic);

struct MapChoice {
    ColourMapSettings colour;
    OpacityMapSettings opacity;
    std::string why;  // one line for the user: what was chosen and from what
};

// Hounsfield and stored CT: the skin-and-bone presets in their units. Relative: the warm MRI
// colours over the range, and an opacity that is zero up to Otsu's threshold between background
// and object and rises to a surface by a quarter of the way to the 99th percentile (so the
// background never fogs the view).
MapChoice choose_maps(const VolumeValues& values, UnitsSetting setting = UnitsSetting::automatic);
MapChoice choose_maps(const Volume& volume, UnitsSetting setting = UnitsSetting::automatic);

}  // namespace vs
