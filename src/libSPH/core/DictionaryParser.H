#pragma once
// Builds a Dictionary from tokens: entries, sub-dictionaries, #include,
// #remove and $macro expansion (resolved while parsing, in the scopes known
// at that point, as OpenFOAM does).
#include "Dictionary.H"
#include "Token.H"

#include <string>
#include <vector>

namespace sph
{

class DictionaryParser
{
public:
    explicit DictionaryParser(Dictionary& root);

    void parseFile(const std::string& path, Dictionary& into, const Token* includedFrom);
    void parseText(const std::string& text, const std::string& fileName, Dictionary& into);

    // Parses tokens[pos..] into 'into'; with untilBrace, stops after the '}'
    // that closes 'into' (opened by 'open').
    void parseEntries(const std::vector<Token>& tokens, std::size_t& pos, Dictionary& into,
                      const Token* open);

private:
    void parseDirective(const std::vector<Token>& tokens, std::size_t& pos, Dictionary& into);
    void parseKeywordEntry(const std::vector<Token>& tokens, std::size_t& pos, Dictionary& into);
    void appendExpanded(const Token& t, std::vector<Token>& value, const std::string& keyword,
                        bool onlyToken, const Entry** dictMacro);

    // $name look-up in the scopes being parsed; nullptr when not found.
    const Entry* resolve(const std::string& macro) const;
    std::string expandInString(const Token& t, const std::string& keyword);
    std::string includePath(const Token& directive, const Token& arg) const;

    std::vector<Dictionary*> scopes_;
    int includeDepth_ = 0;
};

} // namespace sph
