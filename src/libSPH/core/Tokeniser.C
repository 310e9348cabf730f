#include "Tokeniser.H"
#include "error.H"

#include <cctype>
#include <cstdlib>

namespace sph
{

bool isWordDelimiter(char c)
{
    return std::isspace(static_cast<unsigned char>(c)) || c == ';' || c == '{' || c == '}'
        || c == '(' || c == ')' || c == '[' || c == ']' || c == '"';
}

static bool looksNumeric(const std::string& w)
{
    // A number starts with a digit, or a sign or '.' followed by a digit.
    std::size_t i = 0;
    if (i < w.size() && (w[i] == '-' || w[i] == '+'))
    {
        ++i;
    }
    if (i < w.size() && w[i] == '.')
    {
        ++i;
    }
    return i < w.size() && std::isdigit(static_cast<unsigned char>(w[i]));
}

Tokeniser::Tokeniser(const std::string& text, std::shared_ptr<const std::string> file, int firstLine)
    : text_(text), file_(std::move(file)), line_(firstLine)
{
}

void Tokeniser::fail(const std::string& what, int line) const
{
    throw FatalIOError(what, *file_, line, "");
}

std::size_t Tokeniser::skipSpace()
{
    const std::size_t n = text_.size();
    while (pos_ < n)
    {
        const char c = text_[pos_];
        if (c == '\n')
        {
            ++line_;
            ++pos_;
        }
        else if (std::isspace(static_cast<unsigned char>(c)))
        {
            ++pos_;
        }
        else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '/')
        {
            while (pos_ < n && text_[pos_] != '\n')
            {
                ++pos_;
            }
        }
        else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '*')
        {
            const int startLine = line_;
            pos_ += 2;
            while (pos_ + 1 < n && !(text_[pos_] == '*' && text_[pos_ + 1] == '/'))
            {
                if (text_[pos_] == '\n')
                {
                    ++line_;
                }
                ++pos_;
            }
            if (pos_ + 1 >= n)
            {
                fail("Unterminated /* comment opened at line " + std::to_string(startLine), startLine);
            }
            pos_ += 2;
        }
        else
        {
            break;
        }
    }
    return pos_;
}

bool Tokeniser::next(Token& t)
{
    skipSpace();
    const std::size_t n = text_.size();
    if (pos_ >= n)
    {
        return false;
    }
    t = Token();
    t.file = file_;
    t.line = line_;
    const char c = text_[pos_];

    if (c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']')
    {
        t.type = Token::Type::Punct;
        t.text = std::string(1, c);
        ++pos_;
        return true;
    }
    if (c == '"')
    {
        const int startLine = line_;
        t.type = Token::Type::String;
        ++pos_;
        while (pos_ < n && text_[pos_] != '"')
        {
            char ch = text_[pos_];
            if (ch == '\\' && pos_ + 1 < n && (text_[pos_ + 1] == '"' || text_[pos_ + 1] == '\\'))
            {
                ch = text_[++pos_];
            }
            else if (ch == '\n')
            {
                ++line_;
            }
            t.text += ch;
            ++pos_;
        }
        if (pos_ >= n)
        {
            fail("Unterminated string \"" + t.text.substr(0, 40) + "\" started at line "
                     + std::to_string(startLine),
                 startLine);
        }
        ++pos_;
        return true;
    }

    // A word runs to the next delimiter; "${a.b}" keeps its braces.
    const std::size_t start = pos_;
    if (c == '$' && pos_ + 1 < n && text_[pos_ + 1] == '{')
    {
        while (pos_ < n && text_[pos_] != '}' && text_[pos_] != '\n')
        {
            ++pos_;
        }
        if (pos_ >= n || text_[pos_] != '}')
        {
            fail("Unterminated ${...} macro", line_);
        }
        ++pos_;
    }
    else
    {
        while (pos_ < n && !isWordDelimiter(text_[pos_]))
        {
            if (text_[pos_] == '/' && pos_ + 1 < n && (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*'))
            {
                break;
            }
            ++pos_;
        }
    }
    t.text = text_.substr(start, pos_ - start);
    if (looksNumeric(t.text))
    {
        char* end = nullptr;
        t.number = std::strtod(t.text.c_str(), &end);
        if (end && *end == '\0')
        {
            t.type = Token::Type::Number;
            t.integer = t.text.find_first_of(".eE") == std::string::npos;
            return true;
        }
    }
    t.type = Token::Type::Word;
    return true;
}

bool Tokeniser::readNumber(double& v)
{
    skipSpace();
    if (pos_ >= text_.size())
    {
        return false;
    }
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    v = std::strtod(begin, &end);
    if (end == begin)
    {
        return false;
    }
    pos_ += static_cast<std::size_t>(end - begin);
    return true;
}

bool Tokeniser::readInteger(long& v)
{
    skipSpace();
    if (pos_ >= text_.size())
    {
        return false;
    }
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    v = std::strtol(begin, &end, 10);
    if (end == begin || (*end == '.' || *end == 'e' || *end == 'E'))
    {
        return false;
    }
    pos_ += static_cast<std::size_t>(end - begin);
    return true;
}

bool Tokeniser::readChar(char c)
{
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == c)
    {
        ++pos_;
        return true;
    }
    return false;
}

char Tokeniser::peekChar()
{
    skipSpace();
    return pos_ < text_.size() ? text_[pos_] : '\0';
}

// The keyword of the entry that the last of 'tokens' belongs to, or "" when
// they end between entries: the tokeniser knows no keywords, but its errors
// (an unterminated string or comment) should name one, as the others do.
static std::string openEntryKeyword(const std::vector<Token>& tokens)
{
    std::string keyword;
    std::size_t nValue = 0;  // tokens of the value read so far
    int depth = 0;           // brackets open in the value
    for (const Token& t : tokens)
    {
        const bool punct = t.type == Token::Type::Punct;
        if (keyword.empty())
        {
            // ';' and '}' between entries open none, nor does "$dict" (a
            // merge, complete in itself).
            if (!punct && !(t.isWord() && t.text[0] == '$'))
            {
                keyword = t.text;
                nValue = 0;
                depth = 0;
            }
            continue;
        }
        if (depth == 0
            && (t.isPunct(';') || t.isPunct('}') || (nValue == 0 && t.isPunct('{'))))
        {
            // End of the entry, or "keyword {" opening a sub-dictionary.
            keyword.clear();
            continue;
        }
        if (t.isPunct('(') || t.isPunct('[') || t.isPunct('{'))
        {
            ++depth;
        }
        else if ((t.isPunct(')') || t.isPunct(']') || t.isPunct('}')) && depth > 0)
        {
            --depth;
        }
        ++nValue;
        if (keyword[0] == '#' && depth == 0)
        {
            // A directive takes one argument and no ';'.
            keyword.clear();
        }
    }
    return keyword;
}

std::vector<Token> Tokeniser::all(const std::string& text, std::shared_ptr<const std::string> file)
{
    Tokeniser tok(text, std::move(file));
    std::vector<Token> tokens;
    Token t;
    try
    {
        while (tok.next(t))
        {
            tokens.push_back(t);
        }
    }
    catch (const FatalIOError& e)
    {
        throw FatalIOError(e.message(), e.file(), e.line(), openEntryKeyword(tokens));
    }
    return tokens;
}

} // namespace sph
