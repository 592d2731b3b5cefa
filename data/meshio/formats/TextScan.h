// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Small, locale-independent text helpers shared by the text-format parsers.
// std::from_chars/to_chars are used because Qt calls setlocale(LC_ALL, ""),
// which would make strtod read "1,5" in some locales.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace qv {

// Iterates over lines ("\n" or "\r\n"), counting from 1.
class TextLines {
public:
  explicit TextLines(std::string_view text);
  bool next(std::string_view& line);
  std::size_t lineNumber() const { return line_; }
  std::size_t offset() const { return pos_; } // of the next unread byte

private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

// Splits on blanks; a '#' (when commentChar is set) ends the line.
void splitTokens(std::string_view line, std::vector<std::string_view>& out, char commentChar = '#');

enum class NumberStatus { Ok, Invalid, NonFinite, OutOfRange };

// Parses a whole token as a decimal real that fits a float.
NumberStatus parseFloat(std::string_view token, float& out);
// Parses a whole token as a decimal integer.
bool parseInteger(std::string_view token, long long& out);

// "a non-finite coordinate (nan)", "an invalid coordinate 'abc'", ...
std::string numberProblem(NumberStatus status, std::string_view token, const char* what);
// The token shortened (to `maxLength` characters, "..." after) and made
// printable for a one-line message; quoted() adds ''. A file's token is kept
// short; a whole message (VTK's, with its line and column) gets a larger bound.
std::string printable(std::string_view token, std::size_t maxLength = 32);
std::string quoted(std::string_view token);
// "1 vertex", "3 vertices".
std::string counted(std::size_t n, const char* singular, const char* pluralForm);

// Rejects bytes a text format cannot contain (NUL), and skips a UTF-8 BOM.
std::string_view checkedText(std::string_view bytes, const char* formatName);

void appendNumber(std::string& out, float value);
void appendNumber(std::string& out, long long value);

} // namespace qv
