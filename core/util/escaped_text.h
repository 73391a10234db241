// Text from the outside (paths above all) made safe for JSON and for one-line messages.
#pragma once

#include <string>
#include <string_view>

namespace vs {

// `text` with every byte that is not part of valid UTF-8 written as the four characters \xNN
// (as the shell's $'...' spells it), so that it can go into JSON, which holds only UTF-8; valid
// text comes back unchanged. A literal backslash is kept as it is, so a path that itself holds
// "\x" followed by two hex digits reads the same as an escaped byte.
std::string escape_invalid_utf8(std::string_view text);

// `text` as one line for a terminal: invalid UTF-8 as above, newline, carriage return and tab as
// \n, \r and \t, and every other control character as \xNN, so a path holding a newline cannot
// split an error line in two or send escape sequences to the terminal.
std::string one_line(std::string_view text);

}  // namespace vs
