// README.md's commands run as written on a fresh clone, and every file and link it names exists.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = VSEEDS_SOURCE_DIR;
const fs::path kBuild = VSEEDS_BINARY_DIR;

std::string readme_text() {
    std::ifstream in(kSource / "README.md");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The lines of README.md's ```sh blocks, without their trailing comments.
std::vector<std::string> shell_commands() {
    std::vector<std::string> commands;
    std::istringstream lines(readme_text());
    bool in_block = false;
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("```", 0) == 0) {
            in_block = !in_block && line == "```sh";
            continue;
        }
        if (!in_block) continue;
        // A comment starts at a '#' after a space outside quotes.
        char quote = 0;
        for (std::size_t i = 0; i < line.size(); ++i) {
            const char c = line[i];
            if (quote) {
                if (c == quote) quote = 0;
            } else if (c == '\'' || c == '"') {
                quote = c;
            } else if (c == '#' && (i == 0 || line[i - 1] == ' ')) {
                line.resize(i);
                break;
            }
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        if (!line.empty()) commands.push_back(line);
    }
    return commands;
}

// Splits a command as sh would for words without expansions: whitespace, single and double quotes.
std::vector<std::string> words(const std::string& command) {
    std::vector<std::string> out;
    std::string word;
    bool any = false;
    char quote = 0;
    for (const char c : command) {
        if (quote) {
            if (c == quote) quote = 0;
            else word += c;
        } else if (c == '\'' || c == '"') {
            quote = c;
            any = true;
        } else if (c == ' ' || c == '\t') {
            if (any || !word.empty()) out.push_back(word);
            word.clear();
            any = false;
        } else {
            word += c;
        }
    }
    if (any || !word.empty()) out.push_back(word);
    return out;
}

bool is_number(const std::string& w) {
    char* end = nullptr;
    std::strtod(w.c_str(), &end);
    return !w.empty() && *end == '\0';
}

// The words of a command that name files: not the program, not flags, not a --set's key=value,
// not numbers; a word with a '/' or a '.' in it is a path.
std::vector<std::string> named_files(const std::vector<std::string>& w) {
    std::vector<std::string> files;
    for (std::size_t i = 1; i < w.size(); ++i) {
        if (w[i].rfind("-", 0) == 0 || w[i - 1] == "--set" || is_number(w[i])) continue;
        if (w[i].find('/') != std::string::npos || w[i].find('.') != std::string::npos) files.push_back(w[i]);
    }
    return files;
}

TEST(ReadmeCommands, NameScriptsAndBinariesThatExist) {
    const std::vector<std::string> commands = shell_commands();
    int scripts = 0, binaries = 0;
    for (const std::string& c : commands) {
        const std::string program = words(c).at(0);
        if (program.rfind("scripts/", 0) == 0) {
            ++scripts;
            EXPECT_EQ(::access((kSource / program).c_str(), X_OK), 0) << "README.md runs " << program
                                                                      << ", which is not an executable script";
        } else if (program.rfind("build/", 0) == 0) {
            ++binaries;
            EXPECT_TRUE(fs::exists(kBuild / program.substr(6))) << "README.md runs " << program << ", which the build "
                                                                << "does not make";
        } else {
            ADD_FAILURE() << "README.md runs \"" << c << "\": this test knows only scripts/ and build/ programs";
        }
    }
    // The two setup commands, and the vseeds-render examples.
    EXPECT_GE(scripts, 2);
    EXPECT_GE(binaries, 3);
}

// Runs every build/ command in order in one empty folder that sees the build as build/ and the
// assets as assets/, as a fresh clone does from its source folder; the scripts/ commands set up
// the machine and are run by CI itself. Afterwards every file a command named exists: its
// inputs, and the outputs it wrote.
TEST(ReadmeCommands, RunAsWritten) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("vseeds_readme_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::create_directory_symlink(kBuild, dir / "build");
    fs::create_directory_symlink(kSource / "assets", dir / "assets");
    for (const std::string& c : shell_commands()) {
        const std::vector<std::string> w = words(c);
        if (w.at(0).rfind("build/", 0) != 0) continue;
        const std::string log = (dir / "command.log").string();
        const int status = std::system(("cd '" + dir.string() + "' && " + c + " > '" + log + "' 2>&1").c_str());
        std::ifstream in(log);
        const std::string output((std::istreambuf_iterator<char>(in)), {});
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "README.md's command failed:\n  " << c << "\n"
                                                                   << output;
        for (const std::string& f : named_files(w))
            EXPECT_TRUE(fs::exists(dir / f)) << "README.md's command names " << f << ", which does not exist after it "
                                             << "ran:\n  " << c;
    }
    fs::remove_all(dir);
}

TEST(ReadmeCommands, LinksPointAtFilesThatExist) {
    const std::string text = readme_text();
    const std::regex link(R"(\]\(([^)#]+)\))");
    int links = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator(); ++it) {
        const std::string target = (*it)[1];
        if (target.find("://") != std::string::npos) continue;
        ++links;
        EXPECT_TRUE(fs::exists(kSource / target)) << "README.md links to " << target << ", which does not exist";
    }
    EXPECT_GT(links, 0);
}

}  // namespace
