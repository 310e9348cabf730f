#include "Dictionary.H"
#include "DictionaryParser.H"
#include "Tokeniser.H"
#include "error.H"

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>

namespace sph
{

Dictionary::Dictionary(std::string name, std::shared_ptr<const std::string> file, int startLine)
    : name_(std::move(name)), file_(std::move(file)), startLine_(startLine), endLine_(startLine)
{
}

Dictionary Dictionary::read(const std::string& path)
{
    Dictionary dict(path);
    DictionaryParser parser(dict);
    parser.parseFile(path, dict, nullptr);
    if (const Dictionary* header = dict.findDict("FoamFile"))
    {
        header->markUsed("version");
        header->markUsed("format");
        header->markUsed("class");
        header->markUsed("object");
        header->markUsed("location");
        header->markUsed("arch");
        header->markUsed("note");
        dict.markUsed("FoamFile");
    }
    return dict;
}

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName)
{
    Dictionary dict(fileName);
    DictionaryParser parser(dict);
    parser.parseText(text, fileName, dict);
    return dict;
}

const std::string& Dictionary::fileName() const
{
    static const std::string unknown("<unknown>");
    return file_ ? *file_ : unknown;
}

const Entry* Dictionary::findEntry(const std::string& key) const
{
    asked_.insert(key);
    // The exact spelling first, patterns included (as OpenFOAM's hashed
    // look-up does): "(left|right)Wall" does not match itself as a regex, but
    // set(), remove(), merging and fatal() all need to find it by its name.
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
    {
        if (it->keyword() == key)
        {
            used_.insert(key);
            return &*it;
        }
    }
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
    {
        if (it->isPattern())
        {
            try
            {
                if (std::regex_match(key, std::regex(it->keyword())))
                {
                    used_.insert(it->keyword());
                    return &*it;
                }
            }
            catch (const std::regex_error&)
            {
                // A quoted keyword that is not a valid pattern matches only
                // itself, which the loop above has tried.
            }
        }
    }
    return nullptr;
}

const Entry* Dictionary::findScoped(const std::string& scopedKey) const
{
    // A keyword spelt with its dots wins ("a.b 1;"), but a pattern only when
    // no part of the name is a sub-dictionary: "inlet.*" matches "inlet1.u"
    // whole, which means u in the dictionary that "inlet.*" gives for inlet1.
    const Entry* whole = findEntry(scopedKey);
    if (whole && (!whole->isPattern() || whole->keyword() == scopedKey))
    {
        return whole;
    }
    // Split at the first dot that names a sub-dictionary.
    for (std::size_t dot = scopedKey.find('.'); dot != std::string::npos; dot = scopedKey.find('.', dot + 1))
    {
        const Entry* head = findEntry(scopedKey.substr(0, dot));
        if (head && head->isDict())
        {
            whole = nullptr;
            if (const Entry* e = head->dict().findScoped(scopedKey.substr(dot + 1)))
            {
                return e;
            }
        }
    }
    return whole;
}

static std::string closestKeys(const std::vector<std::string>& keys)
{
    std::string s;
    for (const auto& k : keys)
    {
        if (k != "FoamFile")
        {
            s += (s.empty() ? "" : " ") + k;
        }
    }
    return s.empty() ? "none" : s;
}

const Entry& Dictionary::lookupEntry(const std::string& key) const
{
    const Entry* e = findEntry(key);
    if (!e)
    {
        fatal(key, "Keyword '" + key + "' is undefined in dictionary " + name_ + " (keywords present: "
                       + closestKeys(keys()) + ")");
    }
    return *e;
}

const Entry& Dictionary::lookupPrimitive(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    if (e.isDict())
    {
        fatal(key, "Entry '" + key + "' in dictionary " + name_
                       + " is a dictionary { ... } but a value was expected");
    }
    return e;
}

const Dictionary* Dictionary::findDict(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->isDict() ? &e->dict() : nullptr;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    if (!e.isDict())
    {
        fatal(key, "Entry '" + key + "' in dictionary " + name_
                       + " is a value but a sub-dictionary { ... } was expected");
    }
    return e.dict();
}

bool Dictionary::isDict(const std::string& key) const
{
    return findDict(key) != nullptr;
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    for (const auto& e : entries_)
    {
        k.push_back(e.keyword());
    }
    return k;
}

void Dictionary::fatal(const std::string& key, const std::string& message) const
{
    // findEntry, not the exact keyword: an entry matched by a "pattern" is
    // the one the message is about.
    if (const Entry* e = findEntry(key))
    {
        throw FatalIOError(message, e->fileName(), e->line(), key);
    }
    // Missing keyword: point at the dictionary that should hold it.
    std::string where = fileName();
    throw FatalIOError(message, where, startLine_, key);
}

void Dictionary::fatalAt(const Token& t, const std::string& key, const std::string& message) const
{
    throw FatalIOError(message, t.fileName(), t.line, key);
}

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& valid) const
{
    const std::string w = get<std::string>(key);
    if (std::find(valid.begin(), valid.end(), w) == valid.end())
    {
        std::string list;
        for (const auto& v : valid)
        {
            list += "    " + v + "\n";
        }
        fatal(key, "Unknown " + key + " '" + w + "' in dictionary " + name_ + "\n\nValid " + key
                       + " types are :\n" + std::to_string(valid.size()) + "\n(\n" + list + ")");
    }
    return w;
}

std::string Dictionary::getChoiceOrDefault(const std::string& key, const std::vector<std::string>& valid,
                                           const std::string& deflt) const
{
    return found(key) ? getChoice(key, valid) : deflt;
}

std::vector<Dictionary> Dictionary::getDictList(const std::string& key) const
{
    const Entry& e = lookupPrimitive(key);
    const auto& t = e.tokens();
    TokenCursor cur(t, e, *this);
    cur.expectPunct('(', "to open a list of dictionaries");
    std::vector<Dictionary> list;
    std::size_t pos = 1;
    while (true)
    {
        if (pos >= t.size())
        {
            cur.fail("List of dictionaries '" + key + "' is not closed by ')'", &t.front());
        }
        if (t[pos].isPunct(')'))
        {
            ++pos;
            break;
        }
        std::string itemName = key + "[" + std::to_string(list.size()) + "]";
        if ((t[pos].isWord() || t[pos].isString()) && pos + 1 < t.size() && t[pos + 1].isPunct('{'))
        {
            itemName = t[pos].text;
            ++pos;
        }
        if (!t[pos].isPunct('{'))
        {
            throw FatalIOError("List '" + key + "' in dictionary " + name_
                                   + " must hold dictionaries { ... }, found " + t[pos].describe(),
                               t[pos].fileName(), t[pos].line, key);
        }
        Dictionary item(name_ + "." + itemName, t[pos].file, t[pos].line);
        const Token& open = t[pos++];
        // Macros were expanded when the entry was read; parse the braces' content.
        Dictionary scratch;
        DictionaryParser parser(scratch);
        std::vector<Token> inner;
        int depth = 1;
        while (pos < t.size())
        {
            if (t[pos].isPunct('{'))
            {
                ++depth;
            }
            else if (t[pos].isPunct('}') && --depth == 0)
            {
                break;
            }
            inner.push_back(t[pos++]);
        }
        if (pos >= t.size())
        {
            throw FatalIOError("Dictionary in list '" + key + "' opened at line " + std::to_string(open.line)
                                   + " is not closed",
                               open.fileName(), open.line, key);
        }
        ++pos;  // '}'
        std::size_t ip = 0;
        parser.parseEntries(inner, ip, item, nullptr);
        item.setEndLine(t[pos - 1].line);
        list.push_back(std::move(item));
    }
    if (pos != t.size())
    {
        throw FatalIOError("Unexpected " + t[pos].describe() + " after the list '" + key + "'",
                           t[pos].fileName(), t[pos].line, key);
    }
    return list;
}

void Dictionary::set(Entry e)
{
    remove(e.keyword());
    entries_.push_back(std::move(e));
}

void Dictionary::set(const std::string& key, const std::string& valueText)
{
    auto file = std::make_shared<const std::string>("<set " + key + ">");
    std::vector<Token> tokens;
    try
    {
        tokens = Tokeniser::all(valueText, file);
    }
    catch (const FatalIOError& e)
    {
        // The text is a value: the error is about this keyword, not about a
        // word of the text that the tokeniser took for one.
        throw FatalIOError(e.message(), e.file(), e.line(), key);
    }
    set(Entry(key, std::move(tokens), file, 1));
}

void Dictionary::merge(const Dictionary& other)
{
    for (const Entry& e : other.entries_)
    {
        const Entry* mine = findEntry(e.keyword());
        if (mine && mine->isDict() && e.isDict() && mine->keyword() == e.keyword())
        {
            Dictionary merged = mine->dict();
            merged.merge(e.dict());
            set(Entry(e.keyword(), merged, e.isPattern()));
        }
        else
        {
            set(e);
        }
    }
}

bool Dictionary::remove(const std::string& key)
{
    const auto n = entries_.size();
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [&](const Entry& e) { return e.keyword() == key; }),
                   entries_.end());
    return entries_.size() != n;
}

void Dictionary::write(std::ostream& os, int indent) const
{
    const std::string pad(static_cast<std::size_t>(indent) * 4, ' ');
    std::size_t width = 0;
    for (const auto& e : entries_)
    {
        width = std::max(width, e.keyword().size() + (e.isPattern() ? 2 : 0));
    }
    width = std::min<std::size_t>(width + 1, 16);
    for (const auto& e : entries_)
    {
        const std::string key = e.isPattern() ? "\"" + e.keyword() + "\"" : e.keyword();
        if (e.isDict())
        {
            os << pad << key << '\n' << pad << "{\n";
            e.dict().write(os, indent + 1);
            os << pad << "}\n";
        }
        else
        {
            os << pad << key;
            if (!e.tokens().empty())
            {
                os << std::string(key.size() < width ? width - key.size() : 1, ' ') << e.valueText();
            }
            os << ";\n";
        }
    }
}

std::vector<std::string> Dictionary::unusedKeys(bool recursive) const
{
    std::vector<std::string> keys;
    for (const auto& u : unusedEntries(recursive))
    {
        keys.push_back(u.key);
    }
    return keys;
}

// Edit distance (insertions, deletions, substitutions; case ignored).
static std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t above = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1]))
                == std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::vector<Dictionary::UnusedEntry> Dictionary::unusedEntries(bool recursive) const
{
    std::vector<UnusedEntry> unused;
    for (const auto& e : entries_)
    {
        // The header, and plain entries of an #include-d file: such a file
        // holds parameters that several dictionaries share, each using some.
        if (e.keyword() == "FoamFile" || (!e.isDict() && e.fileName() != fileName()))
        {
            continue;
        }
        if (!used_.count(e.keyword()))
        {
            // The nearest keyword the code asked for and did not find: at
            // most two edits away (a third of a short keyword).
            UnusedEntry u{e.keyword(), e.fileName(), e.line(), ""};
            std::size_t best = std::min<std::size_t>(2, (e.keyword().size() + 2) / 3);
            for (const auto& asked : asked_)
            {
                // Present keywords were asked for too (the parser's own
                // look-ups): only an absent one can be what was meant.
                const bool present = std::any_of(entries_.begin(), entries_.end(),
                                                 [&asked](const Entry& x) { return x.keyword() == asked; });
                const std::size_t d = editDistance(e.keyword(), asked);
                if (!present && d <= best)
                {
                    best = d;
                    u.suggestion = asked;
                }
            }
            unused.push_back(u);
        }
        else if (recursive && e.isDict())
        {
            for (auto u : e.dict().unusedEntries(true))
            {
                u.key = e.keyword() + "." + u.key;
                unused.push_back(u);
            }
        }
    }
    return unused;
}

} // namespace sph
