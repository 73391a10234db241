// Label table lines: comments, quoting and strict numbers, with errors naming the file and line.
#include "core/labels/table_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/labels/label_volume.h"
#include "core/util/text_file.h"

namespace vs::labels {

namespace {

constexpr std::uintmax_t kMaxTableBytes = 16u << 20;

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Each line of `text` with its number, CR LF trimmed.
template <class F>
void for_each_line(const std::string& text, F&& f) {
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        f(number, line);
    }
}

std::string trimmed(const std::string& line) {
    const auto first = line.find_first_not_of(" \t");
    return first == std::string::npos ? std::string() : line.substr(first);
}

}  // namespace

void table_error(const std::string& path, int line, const std::string& problem) {
    throw LabelError(path + ": line " + std::to_string(line) + ": " + problem);
}

std::string read_table_text(const std::string& path) {
    const TextFile file = read_text_file(path, kMaxTableBytes);
    if (!file.text) throw LabelError(path + ": " + file.problem);
    return *file.text;
}

std::vector<TableLine> table_lines(const std::string& path, const std::string& text) {
    std::vector<TableLine> lines;
    for_each_line(text, [&](int number, const std::string& raw) {
        const std::string line = trimmed(raw);
        if (line.empty() || line[0] == '#') return;
        TableLine out;
        out.number = number;
        for (std::size_t n = 0; n < line.size();) {
            const unsigned char c = static_cast<unsigned char>(line[n]);
            if (c < 0x20 && c != '\t') table_error(path, number, "holds a control character: not a text table");
            if (is_space(line[n])) {
                ++n;
                continue;
            }
            if (line[n] == '"') {
                const auto close = line.find('"', n + 1);
                if (close == std::string::npos) table_error(path, number, "a quote (\") is not closed");
                out.words.push_back(line.substr(n + 1, close - n - 1));
                out.last_quoted = true;
                n = close + 1;
                continue;
            }
            std::size_t end = n;
            while (end < line.size() && !is_space(line[end]) && line[end] != '"') ++end;
            out.words.push_back(line.substr(n, end - n));
            out.last_quoted = false;
            n = end;
        }
        lines.push_back(std::move(out));
    });
    return lines;
}

std::vector<std::string> table_comments(const std::string& text) {
    std::vector<std::string> comments;
    for_each_line(text, [&](int, const std::string& raw) {
        const std::string line = trimmed(raw);
        if (!line.empty() && line[0] == '#') comments.push_back(line);
    });
    return comments;
}

int integer_in(const std::string& path, int line, const std::string& word, int lo, int hi, const char* what) {
    long long value = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size())
        table_error(path, line, std::string(what) + " \"" + word + "\" is not an integer");
    if (value < lo || value > hi)
        table_error(path, line, std::string(what) + " " + word + " is outside " + std::to_string(lo) + ".." +
                                    std::to_string(hi));
    return int(value);
}

std::uint16_t label_value(const std::string& path, int line, const std::string& word) {
    return std::uint16_t(integer_in(path, line, word, 0, 65535, "label value"));
}

double number_in(const std::string& path, int line, const std::string& word, double lo, double hi, const char* what) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(value))
        table_error(path, line, std::string(what) + " \"" + word + "\" is not a number");
    if (value < lo || value > hi) {
        std::ostringstream range;
        range << lo << ".." << hi;
        table_error(path, line, std::string(what) + " " + word + " is outside " + range.str());
    }
    return value;
}

LabelTable numbered_table(const std::string& path, std::vector<NumberedEntry> entries) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const NumberedEntry& a, const NumberedEntry& b) { return a.entry.value < b.entry.value; });
    std::vector<LabelEntry> plain;
    for (std::size_t n = 0; n < entries.size(); ++n) {
        if (n > 0 && entries[n].entry.value == entries[n - 1].entry.value)
            table_error(path, entries[n].line,
                        "label " + std::to_string(entries[n].entry.value) + " is named a second time (first on line " +
                            std::to_string(entries[n - 1].line) + ")");
        plain.push_back(std::move(entries[n].entry));
    }
    return LabelTable(std::move(plain));
}

}  // namespace vs::labels
