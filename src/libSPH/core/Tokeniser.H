#pragma once
// Splits OpenFOAM-format text into tokens: skips // and /* */ comments,
// reads "strings" with escapes, numbers and words, and reports errors with
// the file and line where they occur.
#include "Token.H"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

class Tokeniser
{
public:
    Tokeniser(const std::string& text, std::shared_ptr<const std::string> file, int firstLine = 1);

    // Next token; false at end of input.
    bool next(Token& t);

    // Skips white space and comments; returns the offset of the next character.
    std::size_t skipSpace();

    std::size_t offset() const { return pos_; }
    void setOffset(std::size_t pos) { pos_ = pos; }

    // Fast paths for large lists (field files): skip space, then read one
    // number / expect one character. They return false instead of throwing.
    bool readNumber(double& v);
    bool readInteger(long& v);
    bool readChar(char c);
    char peekChar();
    int line() const { return line_; }
    const std::string& fileName() const { return *file_; }

    // Reads every token of a text at once.
    static std::vector<Token> all(const std::string& text, std::shared_ptr<const std::string> file);

private:
    [[noreturn]] void fail(const std::string& what, int line) const;

    const std::string& text_;
    std::shared_ptr<const std::string> file_;
    std::size_t pos_ = 0;
    int line_;
};

// Characters that end a word.
bool isWordDelimiter(char c);

} // namespace sph
