// The lines of a label table file as words, and the strict number parsing every table reader shares.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/labels/label_table.h"

namespace vs::labels {

struct TableLine {
    int number = 0;                  // 1-based line number in the file
    std::vector<std::string> words;  // split at white space; a "quoted text" is one word, unquoted
    bool last_quoted = false;        // the last word was quoted (ITK-SNAP's label names are)
};

// A table file's text read whole (at most 16 MB; read_text_file refuses folders and FIFOs).
// Throws LabelError naming the file when it cannot be read.
std::string read_table_text(const std::string& path);

// The lines that say something: blank lines and comments ('#' first) left out, CR LF accepted.
// Throws LabelError naming the file and line for an unterminated quote or bytes that are not
// text (a NUL or other control character).
std::vector<TableLine> table_lines(const std::string& path, const std::string& text);
// The comment lines' text, for recognising a format by what its header says.
std::vector<std::string> table_comments(const std::string& text);

// Throws LabelError "<path>: line <n>: <problem>".
[[noreturn]] void table_error(const std::string& path, int line, const std::string& problem);

// A label value: an integer in [0, 65535]; else table_error naming `what`.
std::uint16_t label_value(const std::string& path, int line, const std::string& word);
// An integer in [lo, hi]; else table_error naming `what`.
int integer_in(const std::string& path, int line, const std::string& word, int lo, int hi, const char* what);
// A finite number in [lo, hi]; else table_error naming `what`.
double number_in(const std::string& path, int line, const std::string& word, double lo, double hi, const char* what);

// An entry and the line it came from.
struct NumberedEntry {
    int line = 0;
    LabelEntry entry;
};
// The table of `entries`; table_error naming both lines when a value appears twice.
LabelTable numbered_table(const std::string& path, std::vector<NumberedEntry> entries);

}  // namespace vs::labels
