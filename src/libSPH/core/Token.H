#pragma once
// One lexical token of an OpenFOAM-format file, with where it came from.
#include <memory>
#include <string>

namespace sph
{

struct Token
{
    enum class Type
    {
        Word,      // keyword, model name, yes/no, #directive, $macro
        String,    // "quoted text", quotes removed
        Number,    // 1, -2.5, 1e-6 (text_ keeps the spelling)
        Punct      // one of ; { } ( ) [ ]
    };

    Type type = Type::Word;
    std::string text;       // spelling (for String: contents without quotes)
    double number = 0;      // value when type == Number
    bool integer = false;   // Number written without '.', 'e' or 'E'
    std::shared_ptr<const std::string> file;  // file it was read from
    int line = 0;

    bool isPunct(char c) const { return type == Type::Punct && text[0] == c; }
    bool isWord() const { return type == Type::Word; }
    bool isWord(const char* w) const { return type == Type::Word && text == w; }
    bool isString() const { return type == Type::String; }
    bool isNumber() const { return type == Type::Number; }

    const std::string& fileName() const;

    // Human description for error messages: word 'abc', number 3, '('.
    std::string describe() const;

    // Text as it would be written back to a file.
    std::string spelling() const;
};

} // namespace sph
