// Describing an edit: seeds by number, else the first part of the scene's JSON that differs.
#include "change_words.h"

#include <algorithm>
#include <cctype>
#include <utility>

#include "core/scene_file/scene_json.h"

namespace vs::ui {
namespace {

// "seed 2", "seeds 2 and 3", "seeds 2, 3 and 5".
std::string seeds_named(const std::vector<int>& numbers) {
    if (numbers.size() == 1) return "seed " + std::to_string(numbers[0]);
    std::string s = "seeds ";
    for (std::size_t i = 0; i < numbers.size(); ++i)
        s += (i == 0 ? "" : i + 1 == numbers.size() ? " and " : ", ") + std::to_string(numbers[i]);
    return s;
}

// The numbers in `a` that are not in `b`.
std::vector<int> missing_from(const std::vector<int>& a, const std::vector<int>& b) {
    std::vector<int> out;
    for (const int n : a)
        if (std::find(b.begin(), b.end(), n) == b.end()) out.push_back(n);
    return out;
}

// The seeds kept by both (the same number), as index pairs.
std::vector<std::pair<std::size_t, std::size_t>> kept(const std::vector<int>& a, const std::vector<int>& b) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (const auto at = std::find(b.begin(), b.end(), a[i]); at != b.end()) out.emplace_back(i, std::size_t(at - b.begin()));
    return out;
}

std::string seed_change(const Scene& before, const std::vector<int>& nb, const Scene& after, const std::vector<int>& na) {
    const auto& sb = before.matte.seeds;
    const auto& sa = after.matte.seeds;
    if (nb.size() != sb.size() || na.size() != sa.size()) return "";
    if (const auto planted = missing_from(na, nb); !planted.empty()) return "planted " + seeds_named(planted);
    if (const auto deleted = missing_from(nb, na); !deleted.empty()) return "deleted " + seeds_named(deleted);
    std::vector<int> moved, resized, changed;
    for (const auto& [i, j] : kept(nb, na)) {
        if (sb[i].position != sa[j].position) moved.push_back(nb[i]);
        else if (sb[i].radius != sa[j].radius) resized.push_back(nb[i]);
        else if (!(sb[i] == sa[j])) changed.push_back(nb[i]);
    }
    if (!moved.empty()) return "moved " + seeds_named(moved);
    if (!resized.empty()) return "resized " + seeds_named(resized);
    if (!changed.empty()) return "changed " + seeds_named(changed);
    return "";
}

}  // namespace

std::string describe_change(const Scene& before, const std::vector<int>& nb, const Scene& after,
                            const std::vector<int>& na) {
    if (std::string s = seed_change(before, nb, after, na); !s.empty()) return s;
    const nlohmann::json jb = scene_to_json(before), ja = scene_to_json(after);
    constexpr std::pair<const char*, const char*> kWords[] = {
        {"camera", "moved the camera"},          {"opacity_map", "edited the opacity map"},
        {"colour_map", "edited the colour map"}, {"matte", "changed the matte"},
        {"cut", "changed the cut-away"},         {"volume", "changed the volume settings"},
        {"lighting", "changed the lighting"},    {"sampling", "changed the sampling"},
        {"image", "changed the image size"},     {"render", "changed the render settings"}};
    for (const auto& [key, words] : kWords)
        if (jb.value(key, nlohmann::json()) != ja.value(key, nlohmann::json())) return words;
    return jb == ja ? "" : "changed the scene";
}

bool is_seed_move_or_delete(const std::string& words) {
    return words.starts_with("moved seed") || words.starts_with("deleted seed");
}

std::string as_sentence(std::string words) {
    if (!words.empty()) words[0] = char(std::toupper(static_cast<unsigned char>(words[0])));
    return words;
}

std::string volume_size_words(const Volume& v) {
    const glm::ivec3 d = v.dims();
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z) + " " +
           scalar_type_name(v.source_type());
}

}  // namespace vs::ui
