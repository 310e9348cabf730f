#include "EntryRead.H"
#include "Dictionary.H"
#include "error.H"

#include <climits>
#include <cmath>

namespace sph
{

TokenCursor::TokenCursor(const std::vector<Token>& tokens, const Entry& entry, const Dictionary& dict)
    : tokens_(tokens), entry_(entry), dict_(dict)
{
}

const Token& TokenCursor::peek() const
{
    if (atEnd())
    {
        failExpected("more input");
    }
    return tokens_[pos_];
}

const Token& TokenCursor::peekAt(std::size_t ahead) const
{
    if (pos_ + ahead >= tokens_.size())
    {
        failExpected("more input");
    }
    return tokens_[pos_ + ahead];
}

const Token& TokenCursor::take()
{
    const Token& t = peek();
    ++pos_;
    return t;
}

void TokenCursor::expectPunct(char c, const std::string& context)
{
    if (atEnd() || !peek().isPunct(c))
    {
        failExpected(std::string("'") + c + "' " + context);
    }
    ++pos_;
}

void TokenCursor::expectEnd() const
{
    if (!atEnd())
    {
        fail("Entry '" + entry_.keyword() + "' in dictionary " + dict_.name()
                 + " has unexpected extra input starting at " + tokens_[pos_].describe()
                 + " (a missing ';' before it?)",
             &tokens_[pos_]);
    }
}

void TokenCursor::failExpected(const std::string& what) const
{
    if (atEnd())
    {
        fail("Entry '" + entry_.keyword() + "' in dictionary " + dict_.name() + ": expected " + what
                 + " but the entry ends" + (tokens_.empty() ? " (it has no value)" : ""),
             tokens_.empty() ? nullptr : &tokens_.back());
    }
    fail("Entry '" + entry_.keyword() + "' in dictionary " + dict_.name() + ": expected " + what
             + ", found " + tokens_[pos_].describe(),
         &tokens_[pos_]);
}

void TokenCursor::fail(const std::string& message, const Token* at) const
{
    if (at)
    {
        throw FatalIOError(message, at->fileName(), at->line, entry_.keyword());
    }
    throw FatalIOError(message, entry_.fileName(), entry_.line(), entry_.keyword());
}

double EntryRead<double>::read(TokenCursor& c)
{
    if (c.atEnd() || !c.peek().isNumber())
    {
        c.failExpected(what());
    }
    return c.take().number;
}

float EntryRead<float>::read(TokenCursor& c)
{
    return static_cast<float>(EntryRead<double>::read(c));
}

long EntryRead<long>::read(TokenCursor& c)
{
    if (c.atEnd() || !c.peek().isNumber())
    {
        c.failExpected(what());
    }
    const Token& t = c.peek();
    if (t.number != std::floor(t.number) || std::abs(t.number) > 9.0e18)
    {
        c.failExpected(what());
    }
    c.take();
    return static_cast<long>(t.number);
}

int EntryRead<int>::read(TokenCursor& c)
{
    // Compare with both limits: |INT_MIN| is INT_MAX + 1.
    if (!c.atEnd() && c.peek().isNumber() && (c.peek().number > INT_MAX || c.peek().number < INT_MIN))
    {
        c.failExpected("an integer within +-" + std::to_string(INT_MAX));
    }
    return static_cast<int>(EntryRead<long>::read(c));
}

bool readSwitch(const std::string& w, bool& value)
{
    if (w == "yes" || w == "on" || w == "true")
    {
        value = true;
        return true;
    }
    if (w == "no" || w == "off" || w == "false")
    {
        value = false;
        return true;
    }
    return false;
}

bool EntryRead<bool>::read(TokenCursor& c)
{
    bool value = false;
    if (c.atEnd() || !c.peek().isWord() || !readSwitch(c.peek().text, value))
    {
        c.failExpected(what());
    }
    c.take();
    return value;
}

std::string EntryRead<std::string>::read(TokenCursor& c)
{
    if (c.atEnd() || c.peek().type == Token::Type::Punct)
    {
        c.failExpected(what());
    }
    return c.take().text;
}

Vector EntryRead<Vector>::read(TokenCursor& c)
{
    if (c.atEnd() || !c.peek().isPunct('('))
    {
        c.failExpected(what());
    }
    const Token& open = c.take();
    Vector v;
    for (int i = 0; i < 3; ++i)
    {
        if (c.atEnd() || !c.peek().isNumber())
        {
            if (!c.atEnd() && c.peek().isPunct(')'))
            {
                c.fail("Vector of entry '" + c.keyword() + "' has " + std::to_string(i)
                           + " components, 3 are needed (x y z; 2-D cases give z = 0)",
                       &open);
            }
            c.failExpected("a number as vector component " + std::to_string(i + 1));
        }
        v[i] = c.take().number;
    }
    if (c.atEnd() || !c.peek().isPunct(')'))
    {
        c.fail("Vector of entry '" + c.keyword() + "' has more than 3 components or is not closed by ')'",
               c.atEnd() ? &open : &c.peek());
    }
    c.take();
    return v;
}

DimensionSet EntryRead<DimensionSet>::read(TokenCursor& c)
{
    if (c.atEnd() || !c.peek().isPunct('['))
    {
        c.failExpected(what());
    }
    const Token& open = c.take();
    std::string inside;
    while (!c.atEnd() && !c.peek().isPunct(']'))
    {
        inside += c.take().text + ' ';
    }
    if (c.atEnd())
    {
        c.fail("Dimensions of entry '" + c.keyword() + "' are not closed by ']'", &open);
    }
    c.take();
    try
    {
        return DimensionSet::parse(inside);
    }
    catch (const std::invalid_argument& e)
    {
        c.fail("Malformed dimensions [" + inside + "] of entry '" + c.keyword() + "': " + e.what(), &open);
    }
}

} // namespace sph
