#pragma once
// One keyword of a dictionary: either a list of tokens (a primitive entry)
// or a sub-dictionary.
#include "Token.H"

#include <memory>
#include <string>
#include <vector>

namespace sph
{

class Dictionary;

class Entry
{
public:
    Entry(std::string keyword, std::vector<Token> tokens, std::shared_ptr<const std::string> file,
          int line, bool pattern = false);
    Entry(std::string keyword, const Dictionary& dict, bool pattern = false);
    Entry(const Entry& e);
    Entry(Entry&&) noexcept = default;
    Entry& operator=(const Entry& e);
    Entry& operator=(Entry&&) noexcept = default;
    ~Entry();

    const std::string& keyword() const { return keyword_; }
    bool isDict() const { return static_cast<bool>(dict_); }
    bool isPattern() const { return pattern_; }

    const Dictionary& dict() const { return *dict_; }
    Dictionary& dict() { return *dict_; }
    const std::vector<Token>& tokens() const { return tokens_; }

    const std::string& fileName() const;
    int line() const { return line_; }

    // The tokens as text, e.g. "(0 -9.81 0)".
    std::string valueText() const;

private:
    std::string keyword_;
    std::vector<Token> tokens_;
    std::unique_ptr<Dictionary> dict_;
    std::shared_ptr<const std::string> file_;
    int line_ = 0;
    bool pattern_ = false;
};

} // namespace sph
