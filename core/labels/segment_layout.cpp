// read_segment_layout: the Segment<N>_ keys of a .seg.nrrd header, and the merged labels.
#include "core/labels/segment_layout.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <cmath>
#include <map>
#include <set>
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

// Each segment's merged label (see SegmentLayout).
void merge_values(const std::string& path, SegmentLayout& layout) {
    std::vector<std::size_t> order(layout.segments.size());
    for (std::size_t n = 0; n < order.size(); ++n) order[n] = n;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return layout.segments[a].layer < layout.segments[b].layer;
    });
    std::uint32_t next = 1;
    for (const Segment& s : layout.segments) next = std::max<std::uint32_t>(next, std::uint32_t(s.value) + 1);
    std::set<std::uint16_t> taken;
    for (const std::size_t n : order) {
        Segment& s = layout.segments[n];
        // Value 0 too: its voxels are background whatever its label, but two segments of value 0
        // must still be two entries of the table.
        s.merged = s.value;
        if (taken.insert(s.value).second) continue;
        if (next > 65535)
            throw LabelError(path + ": the segmentation's " + std::to_string(layout.segments.size()) +
                             " segments cannot all be numbered below 65536 once its layers are merged");
        s.merged = std::uint16_t(next++);
        taken.insert(s.merged);
        ++layout.renumbered;
    }
}

}  // namespace

SegmentLayout read_segment_layout(const std::string& path) {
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
    SegmentLayout layout;
    std::map<std::pair<int, std::uint16_t>, std::string> value_owner;
    for (int n = 0;; ++n) {
        const std::string prefix = "Segment" + std::to_string(n) + "_";
        const std::string* name = value_of(prefix + "Name");
        const std::string* id = value_of(prefix + "ID");
        if (!name && !id) break;
        const std::string* layer_text = value_of(prefix + "Layer");
        const std::string* value_text = value_of(prefix + "LabelValue");
        Segment s;
        s.name = name ? *name : *id;
        // Slicer's older files keep one binary layer per segment and state neither key.
        s.layer = layer_text ? int(integer_of(path, prefix + "Layer", *layer_text, 0, 1 << 20)) : value_text ? 0 : n;
        if (value_text) s.value = std::uint16_t(integer_of(path, prefix + "LabelValue", *value_text, 0, 65535));
        else s.value_implied = true;
        if (const std::string* colour = value_of(prefix + "Color")) s.colour = colour_of(path, prefix + "Color", *colour);
        if (const auto [it, fresh] = value_owner.emplace(std::pair(s.layer, s.value), prefix + "LabelValue"); !fresh)
            key_error(path, prefix + "LabelValue",
                      "label " + std::to_string(s.value) + " is also " + it->second + "'s, on the same layer");
        layout.layers = std::max(layout.layers, s.layer + 1);
        layout.segments.push_back(std::move(s));
    }
    merge_values(path, layout);
    return layout;
}

namespace {

// f(labels) on the labels as the u8 or u16 array they are (integer_labels gives only those).
template <class F>
void with_labels(const VoxelStorage& labels, F&& f) {
    if (labels.type() == StorageType::u8) f(labels.as<std::uint8_t>());
    else f(labels.as<std::uint16_t>());
}

// `labels` (of the layer whose merged labels `table` gives) drawn over `out`.
template <class In, class Out>
void draw_over(const In* labels, std::size_t count, const std::vector<std::uint16_t>& table, Out* out,
               std::size_t& overlaps) {
    for (std::size_t n = 0; n < count; ++n)
        if (const In v = labels[n]) {
            overlaps += out[n] != 0 ? 1 : 0;
            out[n] = Out(table[v]);
        }
}

VoxelStorage widened(const VoxelStorage& narrow) {
    VoxelStorage wide = VoxelStorage::allocate(StorageType::u16, narrow.count());
    const std::uint8_t* in = narrow.as<std::uint8_t>();
    std::uint16_t* out = wide.mutable_as<std::uint16_t>();
    for (std::size_t n = 0; n < narrow.count(); ++n) out[n] = in[n];
    return wide;
}

}  // namespace

void merge_segment_layer(const SegmentLayout& layout, int layer, const VoxelStorage& labels, VoxelStorage& merged,
                         std::size_t& overlaps) {
    // The layer's values' merged labels, over every value its voxels can hold.
    std::vector<std::uint16_t> table(labels.type() == StorageType::u8 ? 256 : 65536);
    for (std::size_t v = 0; v < table.size(); ++v) table[v] = std::uint16_t(v);
    bool wide = labels.type() != StorageType::u8;
    for (const Segment& s : layout.segments) {
        if (s.layer == layer && s.value < table.size()) table[s.value] = s.merged;
        wide = wide || s.merged > 255;
    }
    if (merged.count() == 0) {
        // allocate() leaves the memory as it finds it: every voxel starts as background.
        merged = VoxelStorage::allocate(wide ? StorageType::u16 : StorageType::u8, labels.count());
        std::memset(merged.mutable_data(), 0, merged.bytes());
    } else if (wide && merged.type() == StorageType::u8) merged = widened(merged);
    with_labels(labels, [&](const auto* in) {
        if (merged.type() == StorageType::u8) draw_over(in, labels.count(), table, merged.mutable_as<std::uint8_t>(), overlaps);
        else draw_over(in, labels.count(), table, merged.mutable_as<std::uint16_t>(), overlaps);
    });
}

}  // namespace vs::labels
