// Writes the volume and a JSON request for vtk_reference.py, runs it under xvfb-run, reads its JSON.
#include "bench_vtk.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>


namespace vs::bench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string quote(const std::string& s) { return "'" + s + "'"; }

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

json vec(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }

// The parts of a scene's maps VTK needs, in its terms.
json maps_json(const Scene& s) {
    json colours = json::array(), opacities = json::array();
    for (const ColourKey& k : (*s.colour_map.keys())) colours.push_back({k.value, k.rgb.x, k.rgb.y, k.rgb.z});
    for (const OpacityPoint& p : (*s.opacity_map.points())) opacities.push_back({p.value, p.alpha});
    return {{"colour", colours}, {"opacity", opacities}};
}

}  // namespace

VtkRunner::VtkRunner(VtkOptions options) : o_(std::move(options)) { fs::create_directories(o_.work_dir); }

bool VtkRunner::available(std::string& why_not) {
    if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
        why_not = "xvfb-run not found (Debian package xvfb)";
        return false;
    }
    const std::string err = o_.work_dir + "/vtk-probe.err";
    const std::string cmd = o_.python + " -c 'import vtkmodules.vtkRenderingVolume' 2>" + quote(err);
    if (std::system(cmd.c_str()) != 0) {
        why_not = o_.python + " cannot import VTK (Debian package python3-vtk9)";
        return false;
    }
    return true;
}

std::string VtkRunner::raw_file(const BenchScene& b) {
    const std::string path = o_.work_dir + "/" + b.name + ".f32.raw";
    if (!fs::exists(path)) {
        const std::vector<float> v = b.volume->voxels().to_floats();
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(float)));
        if (!out) throw std::runtime_error("cannot write " + path);
    }
    return path;
}

json VtkRunner::run(const BenchScene& b, json request) {
    const Scene& s = b.scene;
    const Volume& vol = *b.volume;
    Scene moved = s, edited = s;
    toggle_camera(moved, s);
    toggle_opacity(edited, s);
    toggle_colour(edited, s);
    const LightingSettings& l = s.lighting;
    request["raw"] = raw_file(b);
    request["dims"] = {vol.nx(), vol.ny(), vol.nz()};
    request["spacing"] = vec(vol.spacing());
    request["dt0"] = vol.voxel_step();
    request["threads"] = o_.threads;
    request["camera"] = {{"target", vec(*s.camera.target)}, {"eye_dir", vec(s.camera.eye_dir)},
                         {"eye_dir_moved", vec(moved.camera.eye_dir)}, {"up", vec(s.camera.up)},
                         {"height", *s.camera.height}};
    request["step"] = s.sampling.step;
    request["lighting"] = {{"ka", l.ka}, {"kd", l.kd}, {"ks", l.ks}, {"m", l.m}};
    request["maps"] = maps_json(s);
    request["maps_edited"] = maps_json(edited);
    const std::string stem = o_.work_dir + "/" + b.name + "-" + request["mode"].get<std::string>();
    std::ofstream(stem + ".request.json") << request.dump(2) << "\n";
    // VTK needs a render window even off screen; xvfb-run gives it an X server. The screen is
    // made larger than the largest image so the window is never clipped.
    const std::string cmd = "xvfb-run -a -s '-screen 0 2048x2048x24' " + o_.python + " " + quote(o_.script) + " " +
                            quote(stem + ".request.json") + " >" + quote(stem + ".answer.json") + " 2>" +
                            quote(stem + ".stderr");
    if (std::system(cmd.c_str()) != 0)
        throw std::runtime_error("vtk_reference.py failed: " + slurp(stem + ".stderr"));
    return json::parse(slurp(stem + ".answer.json"));
}

json VtkRunner::timings(const BenchScene& b, const std::vector<int>& sizes, int repeats) {
    return run(b, {{"mode", "timing"}, {"sizes", sizes}, {"repeats", repeats}});
}

json VtkRunner::convergence(const BenchScene& b, int size, const std::vector<double>& steps, double refine,
                            int repeats) {
    return run(b, {{"mode", "convergence"}, {"size", size}, {"steps", steps}, {"refine", refine},
                   {"repeats", repeats}});
}

}  // namespace vs::bench
