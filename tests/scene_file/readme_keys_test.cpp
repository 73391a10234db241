// docs/scenes.md's table of scene keys is the one the field table generates.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/scene_file/scene_json.h"

namespace vs {
namespace {

const char* kBegin = "<!-- scene keys:";
const char* kEnd = "<!-- end of scene keys -->";

TEST(ReadmeKeys, MatchTheFieldTable) {
    std::ifstream in(std::string(VSEEDS_SOURCE_DIR) + "/docs/scenes.md");
    ASSERT_TRUE(in) << "docs/scenes.md not found";
    std::stringstream text;
    text << in.rdbuf();
    const std::string readme = text.str();
    const auto begin = readme.find(kBegin), end = readme.find(kEnd);
    ASSERT_NE(begin, std::string::npos) << "docs/scenes.md lacks the line starting " << kBegin;
    ASSERT_NE(end, std::string::npos) << "docs/scenes.md lacks " << kEnd;
    const auto table = readme.find('\n', begin) + 1;
    EXPECT_EQ(readme.substr(table, end - table), scene_keys_markdown())
        << "docs/scenes.md's scene key table differs from core/scene/scene_fields.cpp; regenerate it: replace the "
           "lines between the two markers with the output of `build/app/vseeds-render --list-keys`";
}

}  // namespace
}  // namespace vs
