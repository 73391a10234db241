// 3D Slicer's .seg.nrrd segments, from the header's Segment<N>_... key/value pairs.
#include "core/labels/table_readers.h"

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "core/io/load_volume.h"
#include "core/io/nrrd_key_values.h"
#include "core/labels/label_volume.h"

namespace vs::labels {

namespace {

[[noreturn]] void key_error(const std::string& path, const std::string& key, const std::string& problem) {
    throw LabelError(path + ": header key " + key + ": " + problem);
}

long long integer_of(const std::string& path, const std::string& key, const std::string& text, long long lo,
                     long long hi) {
    long long value = 0;
    const auto first = text.find_first_not_of(' '), last = text.find_last_not_of(' ');
    const std::string word = first == std::string::npos ? "" : text.substr(first, last - first + 1);
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size())
        key_error(path, key, "\"" + text + "\" is not an integer");
    if (value < lo || value > hi)
        key_error(path, key, text + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return value;
}

glm::vec3 colour_of(const std::string& path, const std::string& key, const std::string& text) {
    std::istringstream in(text);
    glm::vec3 colour{0.0f};
    for (int c = 0; c < 3; ++c) {
        double v = 0.0;
        if (!(in >> v) || !std::isfinite(v)) key_error(path, key, "\"" + text + "\" is not three numbers (r g b)");
        if (v < 0.0 || v > 1.0) key_error(path, key, "colour component " + std::to_string(v) + " is outside 0..1");
        colour[c] = float(v);
    }
    std::string rest;
    if (in >> rest) key_error(path, key, "\"" + text + "\" is not three numbers (r g b)");
    return colour;
}

}  // namespace

LabelTable read_segment_table(const std::string& path, int layer) {
    io::KeyValues pairs;
    try {
        pairs = io::read_nrrd_key_values(path);
    } catch (const VolumeLoadError& e) {
        throw LabelError(e.what());
    }
    const std::map<std::string, std::string> keys(pairs.begin(), pairs.end());
    const auto value_of = [&](const std::string& key) -> const std::string* {
        const auto it = keys.find(key);
        return it == keys.end() ? nullptr : &it->second;
    };
    std::vector<LabelEntry> entries;
    std::map<std::uint16_t, std::string> value_owner;
    int other_layers = 0, implied_values = 0;
    for (int n = 0;; ++n) {
        const std::string prefix = "Segment" + std::to_string(n) + "_";
        const std::string* name = value_of(prefix + "Name");
        if (!name && !value_of(prefix + "ID")) break;
        const std::string* layer_text = value_of(prefix + "Layer");
        const std::string* value_text = value_of(prefix + "LabelValue");
        // Slicer's older files keep one binary layer per segment and state neither key.
        const long long own_layer = layer_text ? integer_of(path, prefix + "Layer", *layer_text, 0, 1 << 20)
                                    : value_text ? 0
                                                 : n;
        if (own_layer != layer) {
            ++other_layers;
            continue;
        }
        LabelEntry e;
        e.name = name ? *name : value_of(prefix + "ID") ? *value_of(prefix + "ID") : "";
        // Without a label value (the older files) a segment is its layer's 1s.
        if (value_text)
            e.value = std::uint16_t(integer_of(path, prefix + "LabelValue", *value_text, 0, 65535));
        else {
            e.value = 1;
            ++implied_values;
        }
        e.colour = value_of(prefix + "Color") ? colour_of(path, prefix + "Color", *value_of(prefix + "Color"))
                                              : generated_label_colour(e.value);
        if (const auto [it, fresh] = value_owner.emplace(e.value, prefix + "LabelValue"); !fresh)
            key_error(path, prefix + "LabelValue",
                      "label " + std::to_string(e.value) + " is also " + it->second + "'s, on the same layer");
        entries.push_back(std::move(e));
    }
    if (entries.empty() && other_layers == 0)
        throw LabelError(path + ": the header names no segments (no Segment0_Name key): not a 3D Slicer .seg.nrrd");
    LabelTable table(std::move(entries));
    if (other_layers > 0)
        table.add_note(std::to_string(other_layers) + " segment" + (other_layers == 1 ? " lies" : "s lie") +
                       " on other layers than layer " + std::to_string(layer) + ", which is the one read.");
    if (implied_values > 0)
        table.add_note("The header states no Segment<N>_LabelValue: each segment is its layer's 1s.");
    return table;
}

}  // namespace vs::labels
