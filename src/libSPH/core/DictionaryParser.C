#include "DictionaryParser.H"
#include "Tokeniser.H"
#include "error.H"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

namespace sph
{

static constexpr int maxIncludeDepth = 32;

static std::string directoryOf(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

static bool readWholeFile(const std::string& path, std::string& text)
{
    std::ifstream is(path, std::ios::binary);
    if (!is)
    {
        return false;
    }
    std::ostringstream ss;
    ss << is.rdbuf();
    text = ss.str();
    return true;
}

DictionaryParser::DictionaryParser(Dictionary& root)
{
    scopes_.push_back(&root);
}

void DictionaryParser::parseFile(const std::string& path, Dictionary& into, const Token* includedFrom)
{
    std::string text;
    if (!readWholeFile(path, text))
    {
        if (includedFrom)
        {
            throw FatalIOError("Cannot open included file \"" + path + "\"", includedFrom->fileName(),
                               includedFrom->line, includedFrom->text);
        }
        throw FatalIOError("Cannot open file \"" + path + "\" (missing or unreadable)", path, 0, "");
    }
    parseText(text, path, into);
}

void DictionaryParser::parseText(const std::string& text, const std::string& fileName, Dictionary& into)
{
    auto file = std::make_shared<const std::string>(fileName);
    if (!into.file_)
    {
        into.file_ = file;
        into.startLine_ = 1;
        if (into.name_.empty())
        {
            into.name_ = fileName;
        }
    }
    const std::vector<Token> tokens = Tokeniser::all(text, file);
    std::size_t pos = 0;
    parseEntries(tokens, pos, into, nullptr);
    if (into.file_ == file && !tokens.empty() && into.endLine_ < tokens.back().line)
    {
        into.endLine_ = tokens.back().line;
    }
}

void DictionaryParser::parseEntries(const std::vector<Token>& tokens, std::size_t& pos,
                                    Dictionary& into, const Token* open)
{
    while (pos < tokens.size())
    {
        const Token& t = tokens[pos];
        if (t.isPunct('}'))
        {
            if (!open)
            {
                throw FatalIOError("Unexpected '}' with no dictionary open", t.fileName(), t.line, "}");
            }
            into.endLine_ = t.line;
            ++pos;
            return;
        }
        if (t.isPunct(';'))
        {
            ++pos;
        }
        else if (t.isWord() && t.text[0] == '#')
        {
            parseDirective(tokens, pos, into);
        }
        else if (t.isWord() && t.text[0] == '$')
        {
            // "$dict;" at keyword position merges that dictionary here.
            const Entry* e = resolve(t.text);
            if (!e)
            {
                throw FatalIOError("Undefined macro " + t.text + " in dictionary " + into.name(),
                                   t.fileName(), t.line, t.text);
            }
            if (!e->isDict())
            {
                throw FatalIOError("Macro " + t.text + " at keyword position must name a dictionary, but '"
                                       + e->keyword() + "' is a primitive entry",
                                   t.fileName(), t.line, t.text);
            }
            // Merge a copy: the merge may replace the entry that holds the
            // source (e.g. "a { a 1; } $a;").
            const Dictionary source = e->dict();
            into.merge(source);
            ++pos;
        }
        else if (t.isWord() || t.isString())
        {
            parseKeywordEntry(tokens, pos, into);
        }
        else
        {
            throw FatalIOError("Expected a keyword in dictionary " + into.name() + ", found "
                                   + t.describe(),
                               t.fileName(), t.line, t.text);
        }
    }
    if (open)
    {
        // The keyword is what the name adds to the enclosing scope's name (a
        // keyword such as "wall.*" may itself hold dots).
        const std::string& parent = scopes_.size() >= 2 ? scopes_[scopes_.size() - 2]->name() : "";
        const std::string keyword = !parent.empty() && into.name().compare(0, parent.size() + 1, parent + ".") == 0
            ? into.name().substr(parent.size() + 1)
            : into.name().substr(into.name().rfind('.') + 1);
        throw FatalIOError("Dictionary '" + into.name() + "' opened at line " + std::to_string(open->line)
                               + " is not closed: '}' missing before the end of the file",
                           open->fileName(), open->line, keyword);
    }
}

std::string DictionaryParser::includePath(const Token& directive, const Token& arg) const
{
    // Expand $VAR / ${VAR} from the environment and OpenFOAM's <case>, <system>, <constant>.
    std::string raw = arg.text;
    std::string out;
    const char* caseDir = std::getenv("FOAM_CASE");
    for (const char* tag : {"<case>", "<system>", "<constant>"})
    {
        const std::string s(tag);
        if (raw.compare(0, s.size(), s) == 0)
        {
            if (!caseDir)
            {
                throw FatalIOError("Include path " + raw + " uses " + s + " but no case is set",
                                   arg.fileName(), arg.line, directive.text);
            }
            const std::string sub = s == "<case>" ? "" : (s == "<system>" ? "/system" : "/constant");
            raw = std::string(caseDir) + sub + raw.substr(s.size());
        }
    }
    for (std::size_t i = 0; i < raw.size(); ++i)
    {
        if (raw[i] == '$')
        {
            std::size_t j = i + 1;
            std::string name;
            if (j < raw.size() && raw[j] == '{')
            {
                const auto close = raw.find('}', j);
                if (close == std::string::npos)
                {
                    throw FatalIOError("Unterminated ${ in include path " + raw, arg.fileName(), arg.line,
                                       directive.text);
                }
                name = raw.substr(j + 1, close - j - 1);
                i = close;
            }
            else
            {
                while (j < raw.size() && (std::isalnum(static_cast<unsigned char>(raw[j])) || raw[j] == '_'))
                {
                    name += raw[j++];
                }
                i = j - 1;
            }
            const char* v = std::getenv(name.c_str());
            if (!v)
            {
                throw FatalIOError("Environment variable $" + name + " in include path is not set",
                                   arg.fileName(), arg.line, directive.text);
            }
            out += v;
        }
        else
        {
            out += raw[i];
        }
    }
    if (!out.empty() && out[0] != '/')
    {
        out = directoryOf(arg.fileName()) + "/" + out;
    }
    return out;
}

void DictionaryParser::parseDirective(const std::vector<Token>& tokens, std::size_t& pos, Dictionary& into)
{
    const Token& d = tokens[pos++];
    const bool include = d.text == "#include" || d.text == "#includeIfPresent";
    if (!include && d.text != "#remove")
    {
        throw FatalIOError("Unknown directive " + d.text + "; valid directives are #include, "
                               "#includeIfPresent and #remove",
                           d.fileName(), d.line, d.text);
    }
    if (pos >= tokens.size() || !(tokens[pos].isString() || tokens[pos].isWord()))
    {
        throw FatalIOError(d.text + " needs a " + (include ? "file name in quotes" : "keyword"),
                           d.fileName(), d.line, d.text);
    }
    const Token& arg = tokens[pos++];
    if (!include)
    {
        into.remove(arg.text);
        return;
    }
    const std::string path = includePath(d, arg);
    if (d.text == "#includeIfPresent")
    {
        std::ifstream probe(path);
        if (!probe)
        {
            return;
        }
    }
    if (++includeDepth_ > maxIncludeDepth)
    {
        throw FatalIOError("#include nested deeper than " + std::to_string(maxIncludeDepth)
                               + " levels (a file including itself?): \"" + path + "\"",
                           d.fileName(), d.line, d.text);
    }
    // An included file's own FoamFile header does not belong to the includer:
    // keep the includer's header as it was, and where it was (first, for
    // write()). Exact keyword only: a pattern such as ".*" is not a header.
    std::size_t headerAt = into.entries_.size();
    for (std::size_t i = 0; i < into.entries_.size(); ++i)
    {
        if (into.entries_[i].keyword() == "FoamFile")
        {
            headerAt = i;
        }
    }
    std::optional<Entry> header;
    if (headerAt < into.entries_.size())
    {
        header = into.entries_[headerAt];
    }
    parseFile(path, into, &d);
    into.remove("FoamFile");
    if (header)
    {
        headerAt = std::min(headerAt, into.entries_.size());
        into.entries_.insert(into.entries_.begin() + static_cast<std::ptrdiff_t>(headerAt), *header);
    }
    --includeDepth_;
}

void DictionaryParser::parseKeywordEntry(const std::vector<Token>& tokens, std::size_t& pos,
                                         Dictionary& into)
{
    const Token& key = tokens[pos++];
    const bool pattern = key.isString();
    if (pos >= tokens.size())
    {
        throw FatalIOError("Keyword '" + key.text + "' at the end of the file has no value and no ';'",
                           key.fileName(), key.line, key.text);
    }
    if (tokens[pos].isPunct('{'))
    {
        const Token& open = tokens[pos++];
        Dictionary sub(into.name() + "." + key.text, open.file, open.line);
        scopes_.push_back(&sub);
        parseEntries(tokens, pos, sub, &open);
        scopes_.pop_back();
        const Entry* existing = into.findEntry(key.text);
        if (existing && existing->isDict() && existing->keyword() == key.text)
        {
            Dictionary merged = existing->dict();
            merged.merge(sub);
            into.set(Entry(key.text, merged, pattern));
        }
        else
        {
            into.set(Entry(key.text, sub, pattern));
        }
        return;
    }

    std::vector<Token> value;
    std::vector<const Token*> openers;
    const Entry* dictMacro = nullptr;
    const std::size_t first = pos;
    while (true)
    {
        if (pos >= tokens.size())
        {
            if (!openers.empty())
            {
                const Token& o = *openers.back();
                throw FatalIOError("'" + o.text + "' opened at line " + std::to_string(o.line)
                                       + " in entry '" + key.text + "' is never closed",
                                   o.fileName(), o.line, key.text);
            }
            throw FatalIOError("Entry '" + key.text + "' is not terminated by ';' before the end of the file",
                               key.fileName(), key.line, key.text);
        }
        const Token& t = tokens[pos];
        if (openers.empty() && t.isPunct(';'))
        {
            ++pos;
            break;
        }
        if (t.isPunct('(') || t.isPunct('[') || t.isPunct('{'))
        {
            openers.push_back(&t);
        }
        else if (t.isPunct(')') || t.isPunct(']') || t.isPunct('}'))
        {
            if (openers.empty())
            {
                if (t.isPunct('}'))
                {
                    throw FatalIOError("Entry '" + key.text + "' is not terminated by ';' before '}' at line "
                                           + std::to_string(t.line),
                                       key.fileName(), key.line, key.text);
                }
                throw FatalIOError("Unmatched '" + t.text + "' in entry '" + key.text + "'", t.fileName(),
                                   t.line, key.text);
            }
            const char o = openers.back()->text[0];
            const char want = o == '(' ? ')' : (o == '[' ? ']' : '}');
            if (t.text[0] != want)
            {
                throw FatalIOError("'" + t.text + "' in entry '" + key.text + "' closes the '" + openers.back()->text
                                       + "' opened at line " + std::to_string(openers.back()->line)
                                       + "; expected '" + std::string(1, want) + "'",
                                   t.fileName(), t.line, key.text);
            }
            openers.pop_back();
        }
        const bool onlyToken = pos == first && pos + 1 < tokens.size() && tokens[pos + 1].isPunct(';');
        appendExpanded(t, value, key.text, onlyToken, &dictMacro);
        ++pos;
    }
    if (dictMacro)
    {
        Dictionary copy = dictMacro->dict();
        copy.setName(into.name() + "." + key.text);
        // The copy is an entry here, as a primitive macro's tokens are: its
        // own errors (e.g. a missing keyword) point at this line.
        copy.file_ = key.file;
        copy.startLine_ = key.line;
        copy.endLine_ = tokens[pos - 1].line;
        into.set(Entry(key.text, copy, pattern));
        return;
    }
    into.set(Entry(key.text, std::move(value), key.file, key.line, pattern));
}

void DictionaryParser::appendExpanded(const Token& t, std::vector<Token>& value,
                                      const std::string& keyword, bool onlyToken,
                                      const Entry** dictMacro)
{
    if (t.isWord() && t.text.size() > 1 && t.text[0] == '$')
    {
        const Entry* e = resolve(t.text);
        if (!e)
        {
            throw FatalIOError("Undefined macro " + t.text + " in entry '" + keyword + "'", t.fileName(),
                               t.line, keyword);
        }
        if (e->isDict())
        {
            if (!onlyToken)
            {
                throw FatalIOError("Macro " + t.text + " names a dictionary and cannot be used inside a value",
                                   t.fileName(), t.line, keyword);
            }
            *dictMacro = e;
            return;
        }
        for (Token copy : e->tokens())
        {
            // Report the place of use: that is where a reader looks.
            copy.file = t.file;
            copy.line = t.line;
            value.push_back(copy);
        }
        return;
    }
    if (t.isString() && t.text.find('$') != std::string::npos)
    {
        Token copy = t;
        copy.text = expandInString(t, keyword);
        value.push_back(copy);
        return;
    }
    value.push_back(t);
}

std::string DictionaryParser::expandInString(const Token& t, const std::string& keyword)
{
    const std::string& s = t.text;
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        if (s[i] != '$')
        {
            out += s[i];
            continue;
        }
        std::size_t j = i + 1;
        std::string name;
        if (j < s.size() && s[j] == '{')
        {
            const auto close = s.find('}', j);
            if (close == std::string::npos)
            {
                throw FatalIOError("Unterminated ${ in string of entry '" + keyword + "'", t.fileName(),
                                   t.line, keyword);
            }
            name = s.substr(j + 1, close - j - 1);
            j = close + 1;
        }
        else
        {
            // ':' only opens a name ("$:a.b"), so "c ? $a:$b" reads $a and $b.
            if (j < s.size() && s[j] == ':')
            {
                name += s[j++];
            }
            while (j < s.size()
                   && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' || s[j] == '.'))
            {
                name += s[j++];
            }
        }
        // Longest defined name wins: "$L.5" is $L followed by ".5" unless "L.5"
        // resolves. "${a.b}" is delimited: it means a.b or nothing.
        const bool braced = s[i + 1] == '{';
        const Entry* e = nullptr;
        std::string tried = name;
        while (!tried.empty())
        {
            e = resolve("$" + tried);
            if (e)
            {
                break;
            }
            const auto dot = tried.find_last_of('.');
            if (braced || dot == std::string::npos)
            {
                tried.clear();
                break;
            }
            tried = tried.substr(0, dot);
        }
        if (!e || e->isDict())
        {
            const char* env = name.empty() ? nullptr : std::getenv(name.c_str());
            if (env)
            {
                out += env;
                i = j - 1;
                continue;
            }
            throw FatalIOError("Undefined macro $" + name + " in string \"" + s + "\" of entry '" + keyword + "'",
                               t.fileName(), t.line, keyword);
        }
        // A number or word as spelt; a string's contents or several tokens in
        // parentheses, so that "2*$expr" keeps its meaning.
        const auto& tokens = e->tokens();
        if (tokens.size() == 1 && !tokens[0].isString())
        {
            out += tokens[0].text;
        }
        else
        {
            out += "(" + (tokens.size() == 1 ? tokens[0].text : e->valueText()) + ")";
        }
        const std::size_t consumed = braced ? (j - i) : (1 + tried.size());
        i += consumed - 1;
    }
    return out;
}

const Entry* DictionaryParser::resolve(const std::string& macro) const
{
    std::string name = macro.substr(1);
    if (!name.empty() && name.front() == '{' && name.back() == '}')
    {
        name = name.substr(1, name.size() - 2);
    }
    if (name.empty())
    {
        return nullptr;
    }
    std::vector<const Dictionary*> search;
    if (name[0] == ':')
    {
        search.push_back(scopes_.front());
        name = name.substr(1);
    }
    else if (name[0] == '.')
    {
        std::size_t dots = 0;
        while (dots < name.size() && name[dots] == '.')
        {
            ++dots;
        }
        const long level = static_cast<long>(scopes_.size()) - static_cast<long>(dots);
        if (level < 0)
        {
            return nullptr;
        }
        search.push_back(scopes_[level]);
        name = name.substr(dots);
    }
    else
    {
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
        {
            search.push_back(*it);
        }
    }
    // As OpenFOAM: the nearest scope that holds the first component decides;
    // "$a.b" does not fall back to an outer "a" when the nearest one lacks b.
    const std::string head = name.substr(0, name.find('.'));
    for (const Dictionary* d : search)
    {
        const Entry* e = d->findEntry(name);
        if (e && e->keyword() == name)
        {
            return e;  // a keyword spelt with its dots (not a pattern matching it)
        }
        if (d->findEntry(head))
        {
            return d->findScoped(name);
        }
    }
    return nullptr;
}

} // namespace sph
