#include "Token.H"

namespace sph
{

const std::string& Token::fileName() const
{
    static const std::string unknown("<unknown>");
    return file ? *file : unknown;
}

std::string Token::describe() const
{
    switch (type)
    {
        case Type::Word: return "word '" + text + "'";
        case Type::String: return "string \"" + text + "\"";
        case Type::Number: return "number " + text;
        case Type::Punct: return "'" + text + "'";
    }
    return text;
}

std::string Token::spelling() const
{
    if (type != Type::String)
    {
        return text;
    }
    std::string s("\"");
    for (char c : text)
    {
        if (c == '"' || c == '\\')
        {
            s += '\\';
        }
        s += c;
    }
    return s + '"';
}

} // namespace sph
