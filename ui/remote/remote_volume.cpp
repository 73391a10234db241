// Building the described volume and checking that the server's two descriptions agree.
#include "remote_volume.h"

#include <stdexcept>

#include "core/volume/value_stats.h"

namespace vs::ui {

namespace {

ScalarType scalar_type_named(const std::string& name) {
    for (ScalarType t : {ScalarType::u8, ScalarType::i8, ScalarType::u16, ScalarType::i16, ScalarType::u32,
                         ScalarType::i32, ScalarType::f32, ScalarType::f64})
        if (name == scalar_type_name(t)) return t;
    throw std::runtime_error("the server's volume has an unknown source type \"" + name + "\"");
}

}  // namespace

VolumePtr described_volume(const nlohmann::json& summary, const server::VolumeDescription& facts) {
    std::vector<std::uint64_t> coarse;
    try {
        const nlohmann::json& d = summary.at("dims");
        if (glm::ivec3(d.at(0).get<int>(), d.at(1).get<int>(), d.at(2).get<int>()) != facts.dims)
            throw std::runtime_error("the server's welcome and volume_facts give different dimensions");
        coarse = summary.at("histogram").get<std::vector<std::uint64_t>>();
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(std::string("the server's welcome does not describe its volume: ") + e.what());
    }
    if (coarse.size() != 256) throw std::runtime_error("the server's welcome histogram must have 256 bins");
    if (facts.fine_histogram.size() != std::size_t(kStatsBins))
        throw std::runtime_error("the server's volume_facts histogram must have " + std::to_string(kStatsBins) + " bins");
    try {
        auto v = Volume::described(facts.dims, facts.spacing, scalar_type_named(facts.source_type), facts.name, facts.range,
                                   {{256, std::move(coarse)}, {kStatsBins, facts.fine_histogram}});
        v->set_physical_space(facts.space);
        v->set_modality(facts.modality);
        v->set_value_calibration(facts.calibration);
        v->set_frame_count(facts.frames);
        return v;
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(std::string("the server's volume cannot be described here: ") + e.what());
    }
}

}  // namespace vs::ui
