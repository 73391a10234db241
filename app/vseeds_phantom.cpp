// vseeds-phantom: writes a built-in phantom of any size as a raw volume file, for big-volume tests.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/loader_support.h"
#include "core/io/phantom_writer.h"

int main(int argc, char** argv) {
    CLI::App app{"vseeds-phantom: write a built-in phantom as a raw volume (name_XxYxZ_type.raw, little endian)"};
    std::string name = "head", type_name = "uint16", folder = ".";
    std::vector<int> size = {1024, 1024, 1024};
    app.add_option("phantom", name, "uniform, sphere, marschner-lobb or head")->capture_default_str();
    app.add_option("--size", size, "NX NY NZ")->expected(3)->capture_default_str();
    app.add_option("--type", type_name, "uint8, int8, uint16, int16 or float32")->capture_default_str();
    app.add_option("--folder", folder, "where to write it")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    try {
        vs::ScalarType type;
        if (!vs::io::scalar_type_from_name(type_name, type)) throw std::invalid_argument("unknown type \"" + type_name + "\"");
        const glm::ivec3 n(size[0], size[1], size[2]);
        const std::string path = (std::filesystem::path(folder) / vs::io::phantom_raw_name(name, n, type)).string();
        int shown = -1;
        vs::io::write_phantom_raw(vs::phantom_field(name, n), n, type, path, [&](double f) {
            if (int(f * 20) != shown) std::fprintf(stderr, "\r%s: %3d%%", path.c_str(), (shown = int(f * 20)) * 5);
        });
        std::fprintf(stderr, "\n");
        std::printf("%s\n", path.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "\nvseeds-phantom: %s\n", e.what());
        return 1;
    }
}
