#pragma once
// Typed reading of a primitive entry's tokens: numbers, integers, switches,
// words and strings, vectors, lists (N(...), N{value}) and dimension sets.
// Every error names the file and line of the offending token and the keyword.
#include "DimensionSet.H"
#include "Entry.H"
#include "Token.H"
#include "Vector.H"

#include <string>
#include <vector>

namespace sph
{

class Dictionary;

class TokenCursor
{
public:
    TokenCursor(const std::vector<Token>& tokens, const Entry& entry, const Dictionary& dict);

    bool atEnd() const { return pos_ >= tokens_.size(); }
    std::size_t remaining() const { return tokens_.size() - pos_; }
    const Token& peek() const;
    const Token& peekAt(std::size_t ahead) const;
    const Token& take();
    void expectPunct(char c, const std::string& context);
    void expectEnd() const;

    // "expected <what>, found <token>" at the token (or the entry's end).
    [[noreturn]] void failExpected(const std::string& what) const;
    [[noreturn]] void fail(const std::string& message, const Token* at) const;

    const std::string& keyword() const { return entry_.keyword(); }

private:
    const std::vector<Token>& tokens_;
    const Entry& entry_;
    const Dictionary& dict_;
    std::size_t pos_ = 0;
};

template<class T> struct EntryRead;

template<> struct EntryRead<double> { static double read(TokenCursor& c); static const char* what() { return "a number"; } };
template<> struct EntryRead<float> { static float read(TokenCursor& c); static const char* what() { return "a number"; } };
template<> struct EntryRead<int> { static int read(TokenCursor& c); static const char* what() { return "an integer"; } };
template<> struct EntryRead<long> { static long read(TokenCursor& c); static const char* what() { return "an integer"; } };
template<> struct EntryRead<bool> { static bool read(TokenCursor& c); static const char* what() { return "a switch (yes/no/on/off/true/false)"; } };
template<> struct EntryRead<std::string> { static std::string read(TokenCursor& c); static const char* what() { return "a word or string"; } };
template<> struct EntryRead<Vector> { static Vector read(TokenCursor& c); static const char* what() { return "a vector (x y z)"; } };
template<> struct EntryRead<DimensionSet> { static DimensionSet read(TokenCursor& c); static const char* what() { return "dimensions [...]"; } };

// Whether a word is a switch, and its value.
bool readSwitch(const std::string& word, bool& value);

template<class T>
struct EntryRead<std::vector<T>>
{
    static const char* what() { return "a list"; }

    static std::vector<T> read(TokenCursor& c)
    {
        std::vector<T> list;
        long expected = -1;
        if (!c.atEnd() && c.peek().isNumber() && c.remaining() >= 2
            && (c.peekAt(1).isPunct('(') || c.peekAt(1).isPunct('{')))
        {
            const Token& n = c.take();
            // Also beyond what a long holds, where the conversion is undefined.
            if (!n.integer || n.number < 0 || n.number > 9.0e18)
            {
                c.fail("List size " + n.text + " of entry '" + c.keyword()
                           + "' is not a non-negative integer",
                       &n);
            }
            expected = static_cast<long>(n.number);
            if (c.peek().isPunct('{'))
            {
                // N{value}: N copies of one value
                c.take();
                const T value = EntryRead<T>::read(c);
                c.expectPunct('}', "after the value of a uniform list N{value}");
                return std::vector<T>(static_cast<std::size_t>(expected), value);
            }
        }
        if (c.atEnd() || !c.peek().isPunct('('))
        {
            c.failExpected("a list '('");
        }
        const Token& open = c.take();
        while (true)
        {
            if (c.atEnd())
            {
                c.fail("List opened at line " + std::to_string(open.line) + " is not closed by ')'",
                       &open);
            }
            if (c.peek().isPunct(')'))
            {
                c.take();
                break;
            }
            list.push_back(EntryRead<T>::read(c));
        }
        if (expected >= 0 && static_cast<long>(list.size()) != expected)
        {
            c.fail("List of entry '" + c.keyword() + "' declares " + std::to_string(expected)
                       + " elements but holds " + std::to_string(list.size()),
                   &open);
        }
        return list;
    }
};

} // namespace sph
