#pragma once
// Number lists as the original system writes them: "a, b, c;" (a trailing
// ';' ends a list and may be left out) and tables "a, b; c, d;" (rows end
// with ';'). Whitespace and newlines anywhere are ignored. Every value must
// be a finite number; "0." and "8.6E-4" are accepted. Errors throw
// InputError naming the file, the line of the bad value and the element.
#include <string>
#include <string_view>
#include <vector>

namespace simcore {

/// Where a list comes from, for error messages: `line` is the line on which
/// `text` starts (newlines inside the text are counted from there).
struct ListSource {
    std::string file;
    int line = 0;
    std::string element;
};

/// One list. `text` may end with ';'; a ';' elsewhere is an error. Empty
/// text gives an empty list.
std::vector<double> parseNumberList(std::string_view text, const ListSource& src);

/// Rows separated by ';' (the last ';' optional), values by ','. Rows may
/// differ in length (the caller checks the shape). If `rowLines` is given it
/// receives the line on which each row starts.
std::vector<std::vector<double>> parseNumberTable(
    std::string_view text, const ListSource& src, std::vector<int>* rowLines = nullptr);

/// A single finite number (surrounding whitespace and one trailing ';'
/// allowed).
double parseNumber(std::string_view text, const ListSource& src);

/// Parse one finite number from `s` exactly (no surrounding text); false if
/// it is not a number or not finite. Accepts a leading '+', "0.", ".5".
bool parseDouble(std::string_view s, double* out);

/// Format as "a, b, c;" with the shortest text that reads back exactly.
std::string formatNumberList(const std::vector<double>& v);
/// Shortest text that reads back to exactly `v`.
std::string formatNumber(double v);

} // namespace simcore
