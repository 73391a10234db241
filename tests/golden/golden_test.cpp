// Golden images: every case of cases.json rendered by the real vseeds-render and compared with expected/NAME.exr.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

extern char** environ;

namespace {

namespace fs = std::filesystem;
// Ordered, so a case's overrides are applied in the order cases.json lists them.
using json = nlohmann::ordered_json;

// The tolerance, over every channel of every pixel (values are linear, mostly 0..1).
// The refactors these images guard must reproduce them up to float reassociation: the printed
// max abs should then stay near 1e-6 (VSEEDS_GOLDEN_MAX_ABS=1e-5 makes that the limit). Speed
// work may go as far as the project's cached-against-fresh bound, 1/255 max abs, so that is
// the default max-abs limit. Max abs alone would pass a small error spread over the whole
// image, so RMSE has a limit too, 1e-4, set from measurements made with these goldens
// (tests/golden/README.md has the table): renders are bit-identical run to run, at 1 or 2 threads; an uncached
// render of each case is within 1.1e-5 RMSE of its cached golden (1.7e-4 max abs), and early
// termination at 1/1024 within 6.5e-5; a real change costs more: colours 0.2% darker 2.6e-4
// and up (max abs at most 1.5e-3), colour keys moved by 20 of 3272 3.6e-4 and up, a step of 0.55
// for 0.5 7.4e-4 and up. A case may allow a larger RMSE ("max_rmse" in cases.json) where its
// cache is meant to approximate: with 8-bit values the uncached render differs by 1.9e-4.
constexpr double kMaxAbs = 1.0 / 255.0;
constexpr double kMaxRmse = 1e-4;

std::string env_or(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::string(v) : fallback;
}

// Environment overrides let regenerate.sh (and anyone measuring) drive another renderer or
// another case folder through exactly this code.
fs::path golden_dir() { return env_or("VSEEDS_GOLDEN_DIR", VSEEDS_GOLDEN_DIR); }
std::string renderer() { return env_or("VSEEDS_GOLDEN_RENDER", VSEEDS_RENDER); }
bool regenerating() { return env_or("VSEEDS_GOLDEN_REGENERATE", "0") == "1"; }
double max_abs_limit() {
    const std::string v = env_or("VSEEDS_GOLDEN_MAX_ABS", "");
    return v.empty() ? kMaxAbs : std::stod(v);
}

struct Case {
    std::string name;
    json spec;          // the case object from cases.json
    json defaults_set;  // the file's "defaults.set", applied before the case's own
    std::string error;  // cases.json could not be read: the one test reports why
};

// gtest names a failing parameter by this instead of a dump of its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> load_cases() {
    const fs::path file = golden_dir() / "cases.json";
    try {
        std::ifstream in(file);
        if (!in) throw std::runtime_error("cannot open " + file.string());
        const json doc = json::parse(in);
        const json defaults = doc.value("defaults", json::object()).value("set", json::object());
        std::vector<Case> cases;
        const std::regex valid_name("[A-Za-z0-9_]+");
        for (const json& c : doc.at("cases")) {
            const std::string name = c.at("name").get<std::string>();
            if (!std::regex_match(name, valid_name)) throw std::runtime_error("case name \"" + name + "\" must be [A-Za-z0-9_]+");
            for (const Case& seen : cases)
                if (seen.name == name) throw std::runtime_error("case \"" + name + "\" appears twice");
            // Every render must say which path it is meant to take, or the check has nothing to check.
            if (!c.contains("path")) throw std::runtime_error("case \"" + name + "\" has no \"path\"");
            for (const json& step : c.value("steps", json::array()))
                if (!step.contains("path")) throw std::runtime_error("a step of case \"" + name + "\" has no \"path\"");
            cases.push_back({name, c, defaults, ""});
        }
        return cases;
    } catch (const std::exception& e) {
        // Throwing here would abort test discovery with no word of why.
        return {{"cases_json", json::object(), json::object(), file.string() + ": " + e.what()}};
    }
}

// "$GOLDEN/..." names a file in this folder, "$SHARED/..." one in the shared real-data folder.
std::string expand(const std::string& s) {
    if (s.rfind("$GOLDEN/", 0) == 0) return (golden_dir() / s.substr(8)).string();
    if (s.rfind("$SHARED/", 0) == 0) return (fs::path(VSEEDS_SHARED_DATA) / s.substr(8)).lexically_normal().string();
    return s;
}

json expand_strings(json j) {
    if (j.is_string()) return expand(j.get<std::string>());
    // Only containers: nlohmann::json iterates a number or bool as a range of itself.
    if (j.is_structured())
        for (auto& item : j) item = expand_strings(item);
    return j;
}

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct RenderRun {
    int status = -1;
    std::string command;  // the same command, quoted for a shell, to rerun by hand
    std::string err;
};

// Runs the renderer without a shell (JSON overrides are full of quotes), stderr to a file.
RenderRun run_renderer(const std::vector<std::string>& args, const fs::path& err_file) {
    RenderRun r;
    std::vector<char*> argv;
    for (const std::string& a : args) {
        argv.push_back(const_cast<char*>(a.c_str()));
        r.command += (r.command.empty() ? "" : " ") + shell_quote(a);
    }
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
        r.err = std::string("cannot start: ") + std::strerror(spawned);
        return r;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err_file);
    r.err.assign(std::istreambuf_iterator<char>(in), {});
    return r;
}

struct Pixels {
    int width = 0, height = 0;
    std::vector<float> rgb;
    std::string error;
};

Pixels read_exr(const fs::path& path) {
    Pixels p;
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        p.error = "cannot read " + path.string() + ": " + OIIO::geterror();
        return p;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3) {
        p.error = path.string() + " has " + std::to_string(spec.nchannels) + " channels, not RGB";
        return p;
    }
    p.width = spec.width;
    p.height = spec.height;
    p.rgb.resize(std::size_t(p.width) * p.height * 3);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, p.rgb.data()))
        p.error = "cannot read " + path.string() + ": " + in->geterror();
    return p;
}

// Float RGB, zip-compressed (lossless, about half the size), written beside the target and
// renamed so an interrupted regeneration leaves the old image whole.
std::string write_exr(const Pixels& p, const fs::path& path) {
    const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp.exr");
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) return "cannot write " + path.string() + ": " + OIIO::geterror();
    OIIO::ImageSpec spec(p.width, p.height, 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    const bool ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, p.rgb.data());
    const std::string error = ok ? "" : out->geterror();
    if (!out->close() || !ok) return "cannot write " + path.string() + ": " + error;
    std::error_code ec;
    fs::rename(tmp, path, ec);
    return ec ? "cannot write " + path.string() + ": " + ec.message() : "";
}

struct Diff {
    double max_abs = 0.0, rmse = 0.0;
    int x = 0, y = 0, channel = 0;  // where max_abs is
    float expected = 0.0f, actual = 0.0f;
    std::size_t pixels_differing = 0, pixels = 0;
};

Diff compare(const Pixels& expected, const Pixels& actual) {
    Diff d;
    d.pixels = std::size_t(expected.width) * expected.height;
    double sum_sq = 0.0;
    for (std::size_t p = 0; p < d.pixels; ++p) {
        bool differs = false;
        for (int c = 0; c < 3; ++c) {
            const float e = expected.rgb[p * 3 + c], a = actual.rgb[p * 3 + c];
            // A NaN anywhere is a failure, never a silent pass through comparisons.
            const double err = std::isnan(a) != std::isnan(e) ? INFINITY : std::isnan(a) ? 0.0 : std::abs(double(a) - e);
            differs = differs || err > 0.0;
            sum_sq += err * err;
            if (err > d.max_abs) {
                d.max_abs = err;
                d.x = int(p % std::size_t(expected.width));
                d.y = int(p / std::size_t(expected.width));
                d.channel = c;
                d.expected = e;
                d.actual = a;
            }
        }
        d.pixels_differing += differs ? 1 : 0;
    }
    d.rmse = d.pixels ? std::sqrt(sum_sq / double(d.pixels * 3)) : 0.0;
    return d;
}

struct Limits {
    double max_abs = kMaxAbs, rmse = kMaxRmse;
};

std::string describe(const std::string& name, const Diff& d, const Limits& limits) {
    if (d.max_abs == 0.0) return "case " + name + ": identical (" + std::to_string(d.pixels) + " pixels)";
    char text[512];
    std::snprintf(text, sizeof text,
                  "case %s: max abs %.3g (limit %.3g) at pixel (%d, %d) channel %c: expected %.6g, got %.6g; "
                  "RMSE %.3g (limit %.3g); %zu of %zu pixels differ",
                  name.c_str(), d.max_abs, limits.max_abs, d.x, d.y, "RGB"[d.channel], double(d.expected),
                  double(d.actual), d.rmse, limits.rmse, d.pixels_differing, d.pixels);
    return text;
}

// The renderer's arguments for a case: its scene, overrides, and the steps as a sequence file.
// The final render (the last step, or the scene itself without steps) is written to out.
std::vector<std::string> case_arguments(const Case& c, const fs::path& dir, const fs::path& out) {
    std::vector<std::string> args = {renderer()};
    if (c.spec.contains("scene")) args.push_back(expand("$GOLDEN/" + c.spec["scene"].get<std::string>()));
    auto add_sets = [&](const json& sets) {
        for (const auto& item : sets.items()) {
            args.push_back("--set");
            args.push_back(item.key() + "=" + expand_strings(item.value()).dump());
        }
    };
    add_sets(c.defaults_set);
    add_sets(c.spec.value("set", json::object()));
    args.push_back("--stats");
    args.push_back((dir / "stats.json").string());
    const json steps = c.spec.value("steps", json::array());
    if (steps.empty()) {
        args.push_back("-o");
        args.push_back(out.string());
        return args;
    }
    json sequence = json::array();
    for (std::size_t i = 0; i < steps.size(); ++i) {
        json step = {{"set", expand_strings(steps[i].value("set", json::object()))}};
        if (i + 1 == steps.size()) step["out"] = out.string();
        sequence.push_back(step);
    }
    const fs::path seq_file = dir / "sequence.json";
    std::ofstream(seq_file) << sequence.dump(2) << "\n";
    args.push_back("--sequence");
    args.push_back(seq_file.string());
    return args;
}

// Each render's path in the stats file must be the one the case claims to exercise: a
// "recomposite" golden that was in fact rendered fresh would guard nothing it says it does.
void check_paths(const Case& c, const fs::path& stats_file) {
    std::ifstream in(stats_file);
    json stats = json::parse(in, nullptr, false);
    ASSERT_FALSE(stats.is_discarded()) << "case " << c.name << ": unreadable stats file " << stats_file;
    if (!stats.is_array()) stats = json::array({stats});
    const json steps = c.spec.value("steps", json::array());
    ASSERT_EQ(stats.size(), steps.size() + 1) << "case " << c.name << ": one stats entry per render";
    for (std::size_t i = 0; i < stats.size(); ++i) {
        const json& want = i == 0 ? c.spec.at("path") : steps[i - 1].at("path");
        EXPECT_EQ(stats[i].value("path", std::string("?")), want.get<std::string>())
            << "case " << c.name << ": render path of " << (i == 0 ? std::string("the first render") : "step " + std::to_string(i));
    }
    if (c.spec.contains("levels")) {
        std::vector<int> strides;
        for (const json& level : stats.back().at("levels")) strides.push_back(level.at("stride").get<int>());
        EXPECT_EQ(strides, c.spec["levels"].get<std::vector<int>>())
            << "case " << c.name << ": progressive levels (strides) of the final render";
    }
}

// With VSEEDS_GOLDEN_SERVER=1 the renderer is vseeds-server behind vseeds_server_render
// (tests/server), which serves every case but those it cannot by design: the server keeps the
// one volume it opened, so a step that names another volume has nothing to be compared with.
// Returns why the server cannot serve the case, or "".
std::string not_for_the_server(const Case& c) {
    if (env_or("VSEEDS_GOLDEN_SERVER", "0") != "1") return "";
    const json steps = c.spec.value("steps", json::array());
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const json sets = steps[i].value("set", json::object());  // kept: items() refers to it
        for (const auto& item : sets.items())
            if (item.key() == "volume" || item.key().rfind("volume.", 0) == 0)
                return "step " + std::to_string(i + 1) + " sets " + item.key() +
                       ", and the server keeps the one volume it opened";
    }
    return "";
}

class Golden : public ::testing::TestWithParam<Case> {};

TEST_P(Golden, MatchesExpected) {
    const Case& c = GetParam();
    ASSERT_TRUE(c.error.empty()) << c.error;
    if (const std::string why = not_for_the_server(c); !why.empty())
        GTEST_SKIP() << "case " << c.name << " is not served by vseeds-server: " << why;
    if (c.spec.contains("requires")) {
        const std::string needed = expand(c.spec["requires"].get<std::string>());
        if (!fs::exists(needed))
            GTEST_SKIP() << "case " << c.name << " needs " << needed
                         << ", which is absent (real data is not in the repository; VSEEDS_SHARED_DATA names its folder)";
    }
    const fs::path dir = fs::path(::testing::TempDir()) / ("vseeds_golden_" + std::to_string(::getpid())) / c.name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path out = dir / "final.exr";
    const RenderRun run = run_renderer(case_arguments(c, dir, out), dir / "stderr.txt");
    ASSERT_EQ(run.status, 0) << "case " << c.name << ": vseeds-render failed: " << run.err << "\n  command: " << run.command;
    check_paths(c, dir / "stats.json");
    const Pixels actual = read_exr(out);
    ASSERT_TRUE(actual.error.empty()) << actual.error;

    const fs::path expected_file = golden_dir() / "expected" / (c.name + ".exr");
    const Pixels expected = fs::exists(expected_file) ? read_exr(expected_file) : Pixels{0, 0, {}, "missing"};
    const bool same_size = expected.error.empty() && expected.width == actual.width && expected.height == actual.height;
    if (regenerating()) {
        // Only a render that took its claimed paths becomes a golden; an identical image is left
        // alone so regenerating touches only the files whose pixels changed.
        if (HasFailure()) return;
        if (same_size && compare(expected, actual).max_abs == 0.0) {
            std::printf("[ golden   ] %s: unchanged\n", c.name.c_str());
        } else {
            const std::string error = write_exr(actual, expected_file);
            ASSERT_TRUE(error.empty()) << error;
            std::printf("[ golden   ] %s: wrote %s\n", c.name.c_str(), expected_file.c_str());
        }
        std::error_code ec;
        fs::remove_all(dir, ec);
        fs::remove(dir.parent_path(), ec);
        return;
    }
    ASSERT_TRUE(expected.error.empty())
        << "case " << c.name << ": no usable expected image " << expected_file << " (" << expected.error
        << "); tests/golden/regenerate.sh makes it";
    ASSERT_TRUE(same_size) << "case " << c.name << ": image is " << actual.width << "x" << actual.height
                           << ", expected " << expected.width << "x" << expected.height;
    const Limits limits{max_abs_limit(), c.spec.value("max_rmse", kMaxRmse)};
    const Diff d = compare(expected, actual);
    std::printf("[ golden   ] %s\n", describe(c.name, d, limits).c_str());
    RecordProperty("max_abs", std::to_string(d.max_abs));
    RecordProperty("rmse", std::to_string(d.rmse));
    const bool ok = d.max_abs <= limits.max_abs && d.rmse <= limits.rmse;
    if (!ok)
        ADD_FAILURE() << describe(c.name, d, limits) << "\n  rendered image kept at " << out
                      << "\n  command: " << run.command << "\n  compare: oiiotool " << expected_file << " " << out
                      << " --diff";
    if (HasFailure()) return;  // the render stays for a look
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::remove(dir.parent_path(), ec);  // the last case to finish removes the emptied folder
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::ValuesIn(load_cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
