#include "FieldIO.H"
#include "DictionaryParser.H"
#include "Tokeniser.H"
#include "error.H"
#include "fileOps.H"
#include "numberFormat.H"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace sph
{

template<> const char* fieldClassName<double>() { return "scalarField"; }
template<> const char* fieldClassName<int>() { return "labelField"; }
template<> const char* fieldClassName<Vector>() { return "vectorField"; }

static const char* const archString = "LSB;label=32;scalar=64";

WriteFormat writeFormatFromName(const std::string& name)
{
    if (name == "ascii")
    {
        return WriteFormat::ascii;
    }
    if (name == "binary")
    {
        return WriteFormat::binary;
    }
    throw std::invalid_argument("unknown write format '" + name + "' (valid: ascii binary)");
}

const char* writeFormatName(WriteFormat f)
{
    return f == WriteFormat::ascii ? "ascii" : "binary";
}

static void appendValue(std::string& out, double v, int precision) { appendScalar(out, v, precision); }
static void appendValue(std::string& out, int v, int) { appendInteger(out, v); }
static void appendValue(std::string& out, const Vector& v, int precision)
{
    out += '(';
    appendScalar(out, v.x, precision);
    out += ' ';
    appendScalar(out, v.y, precision);
    out += ' ';
    appendScalar(out, v.z, precision);
    out += ')';
}

static std::string headerText(const std::string& object, const std::string& location, const char* cls,
                              WriteFormat format, const Dictionary* extraHeader)
{
    std::string s =
        "/*--------------------------------*- C++ -*----------------------------------*\\\n"
        "|  sphFoam: multiphase SPH toolkit                                            |\n"
        "\\*---------------------------------------------------------------------------*/\n"
        "FoamFile\n{\n"
        "    version     2.0;\n"
        "    format      ";
    s += writeFormatName(format);
    s += ";\n    arch        \"";
    s += archString;
    s += "\";\n    class       ";
    s += cls;
    s += ";\n    location    \"" + location + "\";\n    object      " + object + ";\n";
    if (extraHeader)
    {
        std::ostringstream os;
        extraHeader->write(os, 1);
        s += os.str();
    }
    s += "}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return s;
}

template<class T>
void writeField(const std::string& path, const std::string& object, const std::string& location,
                const std::vector<T>& values, const FieldFormat& format, const Dictionary* extraHeader)
{
    std::ofstream os(path, std::ios::binary);
    if (!os)
    {
        throw FatalError("Cannot write field file \"" + path + "\"");
    }
    std::string text = headerText(object, location, fieldClassName<T>(), format.format, extraHeader);
    appendInteger(text, static_cast<long>(values.size()));
    text += '\n';
    if (format.format == WriteFormat::binary)
    {
        text += '(';
        os.write(text.data(), static_cast<std::streamsize>(text.size()));
        static_assert(sizeof(Vector) == 3 * sizeof(double), "Vector must be three packed doubles");
        os.write(reinterpret_cast<const char*>(values.data()),
                 static_cast<std::streamsize>(values.size() * sizeof(T)));
        text = ")\n";
    }
    else
    {
        text += "(\n";
        std::size_t i = 0;
        for (const T& v : values)
        {
            appendValue(text, v, format.precision);
            text += '\n';
            if (++i % 65536 == 0)
            {
                os.write(text.data(), static_cast<std::streamsize>(text.size()));
                text.clear();
            }
        }
        text += ")\n";
    }
    text += "\n\n// ************************************************************************* //\n";
    os.write(text.data(), static_cast<std::streamsize>(text.size()));
    os.flush();
    if (!os)
    {
        throw FatalError("Writing field file \"" + path + "\" failed (disk full?)");
    }
}

namespace
{

// Parses "FoamFile { ... }" at the start of a field file and leaves the
// tokeniser just after it.
Dictionary parseHeader(Tokeniser& tok, const std::string& path)
{
    Token t;
    if (!tok.next(t) || !t.isWord("FoamFile"))
    {
        throw FatalIOError("Field file does not start with a FoamFile header", path, tok.line(), "FoamFile");
    }
    Token open;
    if (!tok.next(open) || !open.isPunct('{'))
    {
        throw FatalIOError("FoamFile must be followed by '{'", path, tok.line(), "FoamFile");
    }
    std::vector<Token> tokens;
    int depth = 1;
    while (depth > 0)
    {
        if (!tok.next(t))
        {
            throw FatalIOError("FoamFile header opened at line " + std::to_string(open.line) + " is not closed",
                               path, open.line, "FoamFile");
        }
        if (t.isPunct('{'))
        {
            ++depth;
        }
        else if (t.isPunct('}') && --depth == 0)
        {
            break;
        }
        tokens.push_back(t);
    }
    Dictionary header(path + ".FoamFile", open.file, open.line);
    DictionaryParser parser(header);
    std::size_t pos = 0;
    parser.parseEntries(tokens, pos, header, nullptr);
    header.setEndLine(t.line);
    return header;
}

bool readAsciiValue(Tokeniser& tok, double& v) { return tok.readNumber(v); }
bool readAsciiValue(Tokeniser& tok, int& v)
{
    long l;
    if (!tok.readInteger(l))
    {
        return false;
    }
    v = static_cast<int>(l);
    return true;
}
bool readAsciiValue(Tokeniser& tok, Vector& v)
{
    return tok.readChar('(') && tok.readNumber(v.x) && tok.readNumber(v.y) && tok.readNumber(v.z)
        && tok.readChar(')');
}

template<class T> const char* elementName();
template<> const char* elementName<double>() { return "a number"; }
template<> const char* elementName<int>() { return "an integer"; }
template<> const char* elementName<Vector>() { return "a vector (x y z)"; }

} // namespace

Dictionary readFieldHeader(const std::string& path)
{
    const std::string text = readFile(path);
    Tokeniser tok(text, std::make_shared<const std::string>(path));
    return parseHeader(tok, path);
}

template<class T>
std::vector<T> readField(const std::string& path, Dictionary* headerOut)
{
    const std::string text = readFile(path);
    Tokeniser tok(text, std::make_shared<const std::string>(path));
    Dictionary header = parseHeader(tok, path);
    const std::string object = header.getOrDefault<std::string>("object", path);
    const std::string cls = header.get<std::string>("class");
    if (cls != fieldClassName<T>())
    {
        header.fatal("class", "Field '" + object + "' in \"" + path + "\" is a " + cls + ", a "
                                  + fieldClassName<T>() + " was expected");
    }
    const WriteFormat format = [&] {
        const std::string f = header.getOrDefault<std::string>("format", "ascii");
        try
        {
            return writeFormatFromName(f);
        }
        catch (const std::invalid_argument& e)
        {
            header.fatal("format", std::string("Field '") + object + "': " + e.what());
        }
    }();
    if (format == WriteFormat::binary)
    {
        const std::string arch = header.getOrDefault<std::string>("arch", archString);
        if (arch != archString)
        {
            header.fatal("arch", "Field '" + object + "' was written as \"" + arch
                                     + "\"; only \"" + archString + "\" binary files can be read");
        }
    }

    if (headerOut)
    {
        *headerOut = header;
    }
    long n = -1;
    if (!tok.readInteger(n) || n < 0)
    {
        throw FatalIOError("Field '" + object + "': expected the number of elements after the header", path,
                           tok.line(), object);
    }
    std::vector<T> values;
    if (tok.readChar('{'))
    {
        // Uniform list N{value}
        T v{};
        if (!readAsciiValue(tok, v) || !tok.readChar('}'))
        {
            throw FatalIOError("Field '" + object + "': malformed uniform list N{value}", path, tok.line(), object);
        }
        return std::vector<T>(static_cast<std::size_t>(n), v);
    }
    if (format == WriteFormat::binary)
    {
        tok.skipSpace();
        std::size_t pos = tok.offset();
        if (pos >= text.size() || text[pos] != '(')
        {
            throw FatalIOError("Field '" + object + "': expected '(' before the binary data", path, tok.line(),
                               object);
        }
        ++pos;
        const std::size_t bytes = static_cast<std::size_t>(n) * sizeof(T);
        if (pos + bytes + 1 > text.size() || text[pos + bytes] != ')')
        {
            throw FatalIOError("Field '" + object + "': binary data of " + std::to_string(n)
                                   + " elements is truncated or not closed by ')'",
                               path, tok.line(), object);
        }
        values.resize(static_cast<std::size_t>(n));
        std::memcpy(values.data(), text.data() + pos, bytes);
        return values;
    }
    if (!tok.readChar('('))
    {
        throw FatalIOError("Field '" + object + "': expected '(' after the element count", path, tok.line(), object);
    }
    values.reserve(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i)
    {
        T v{};
        if (!readAsciiValue(tok, v))
        {
            throw FatalIOError("Field '" + object + "': element " + std::to_string(i) + " of " + std::to_string(n)
                                   + " is not " + elementName<T>() + " (or the list is too short)",
                               path, tok.line(), object);
        }
        values.push_back(v);
    }
    if (!tok.readChar(')'))
    {
        throw FatalIOError("Field '" + object + "': list holds more than the " + std::to_string(n)
                               + " declared elements, or ')' is missing",
                           path, tok.line(), object);
    }
    return values;
}

template void writeField<double>(const std::string&, const std::string&, const std::string&,
                                 const std::vector<double>&, const FieldFormat&, const Dictionary*);
template void writeField<int>(const std::string&, const std::string&, const std::string&,
                              const std::vector<int>&, const FieldFormat&, const Dictionary*);
template void writeField<Vector>(const std::string&, const std::string&, const std::string&,
                                 const std::vector<Vector>&, const FieldFormat&, const Dictionary*);
template std::vector<double> readField<double>(const std::string&, Dictionary*);
template std::vector<int> readField<int>(const std::string&, Dictionary*);
template std::vector<Vector> readField<Vector>(const std::string&, Dictionary*);

} // namespace sph
