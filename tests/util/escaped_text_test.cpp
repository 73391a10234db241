// Escaping outside text for JSON and for one-line messages.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/util/escaped_text.h"

namespace vs {
namespace {

TEST(EscapedText, ValidUtf8IsKept) {
    for (const std::string s : {"", "plain/path.png", "K\xc3\xb6ln/\xe2\x82\xac.png", "\xf0\x9f\x98\x80"})
        EXPECT_EQ(escape_invalid_utf8(s), s);
}

TEST(EscapedText, EveryInvalidByteIsEscapedAndTheResultIsJson) {
    // A lone continuation byte, an overlong '/', a surrogate, a cut sequence, a byte above F4.
    const std::pair<std::string, std::string> cases[] = {
        {"out/\xff.png", "out/\\xff.png"},   {"\x80", "\\x80"}, {"\xc0\xaf", "\\xc0\\xaf"},
        {"\xed\xa0\x80", "\\xed\\xa0\\x80"}, {"a\xe2\x82", "a\\xe2\\x82"}, {"\xf5\x80\x80\x80", "\\xf5\\x80\\x80\\x80"},
    };
    for (const auto& [in, out] : cases) {
        EXPECT_EQ(escape_invalid_utf8(in), out);
        EXPECT_NO_THROW(nlohmann::json(escape_invalid_utf8(in)).dump()) << out;
    }
}

TEST(EscapedText, OneLineEscapesControlCharacters) {
    EXPECT_EQ(one_line("a\nb\rc\td\x1b[31m\x7f"), "a\\nb\\rc\\td\\x1b[31m\\x7f");
    EXPECT_EQ(one_line("bad \xff byte, good \xc3\xa9"), "bad \\xff byte, good \xc3\xa9");
}

}  // namespace
}  // namespace vs
