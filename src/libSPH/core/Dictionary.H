#pragma once
// An OpenFOAM-format dictionary: FoamFile header, comments, nested
// dictionaries, lists (N(...), N{value}), #include, $macro and $a.b / $:a.b
// scoped expansion, dimensioned entries, switches. Every error names the
// file, the line and the keyword (FatalIOError).
#include "DimensionSet.H"
#include "Entry.H"
#include "EntryRead.H"

#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace sph
{

class Dictionary
{
public:
    Dictionary() = default;
    explicit Dictionary(std::string name, std::shared_ptr<const std::string> file = nullptr,
                        int startLine = 0);

    // Reads a file; a missing or unreadable file is a FatalIOError.
    static Dictionary read(const std::string& path);
    // Parses text; fileName is used in messages and to resolve #include.
    static Dictionary parse(const std::string& text, const std::string& fileName);

    // ---- names and places (for messages)
    const std::string& name() const { return name_; }
    const std::string& fileName() const;
    int startLine() const { return startLine_; }
    int endLine() const { return endLine_; }
    void setEndLine(int l) { endLine_ = l; }

    // ---- look-up (exact keyword first, then "pattern" keywords, last first)
    bool found(const std::string& key) const { return findEntry(key) != nullptr; }
    const Entry* findEntry(const std::string& key) const;
    const Entry& lookupEntry(const std::string& key) const;
    const Dictionary* findDict(const std::string& key) const;
    const Dictionary& subDict(const std::string& key) const;
    bool isDict(const std::string& key) const;
    std::vector<std::string> keys() const;
    const std::vector<Entry>& entries() const { return entries_; }
    std::size_t size() const { return entries_.size(); }

    // Scoped look-up as macros use it: "a.b", ":a.b" (from the top), "..a" (parent).
    // Only works within one parse (scopes are known while parsing); after
    // parsing, "a.b" descends from this dictionary.
    const Entry* findScoped(const std::string& scopedKey) const;

    // ---- typed reading
    template<class T> T get(const std::string& key) const;
    template<class T> T getOrDefault(const std::string& key, const T& deflt) const;
    template<class T> bool readIfPresent(const std::string& key, T& value) const;
    // Reads and checks a condition, e.g. positive: an error says "must be <requirement>".
    template<class T>
    T getCheck(const std::string& key, const std::function<bool(const T&)>& ok,
               const std::string& requirement) const;
    template<class T>
    T getCheckOrDefault(const std::string& key, const T& deflt,
                        const std::function<bool(const T&)>& ok, const std::string& requirement) const;

    // "nu [0 2 -1 0 0 0 0] 1e-6;", "nu nu [m^2/s] 1e-6;" or plain "nu 1e-6;".
    template<class T> T getDimensioned(const std::string& key, const DimensionSet& dims) const;
    template<class T>
    T getDimensionedOrDefault(const std::string& key, const DimensionSet& dims, const T& deflt) const;

    // A word that must be one of the valid names; the error lists them.
    std::string getChoice(const std::string& key, const std::vector<std::string>& valid) const;
    std::string getChoiceOrDefault(const std::string& key, const std::vector<std::string>& valid,
                                   const std::string& deflt) const;

    // "( {..} {..} )" or "( name {..} name {..} )" as dictionaries.
    std::vector<Dictionary> getDictList(const std::string& key) const;

    // ---- errors at a keyword of this dictionary (its line, or the
    //      dictionary's own lines when the keyword is missing)
    [[noreturn]] void fatal(const std::string& key, const std::string& message) const;
    [[noreturn]] void fatalAt(const Token& t, const std::string& key, const std::string& message) const;

    // ---- building
    void set(Entry e);                       // add or replace
    void set(const std::string& key, const std::string& valueText); // parses valueText
    void merge(const Dictionary& other);     // recursive, other wins
    bool remove(const std::string& key);
    void setName(const std::string& n) { name_ = n; }

    // ---- writing, OpenFOAM style
    void write(std::ostream& os, int indent = 0) const;

    // ---- keywords that were never looked up (likely typos)
    std::vector<std::string> unusedKeys(bool recursive = true) const;
    // The same with where each is (file, line) and, where one is near,
    // the keyword looked up but absent that it likely misspells.
    struct UnusedEntry
    {
        std::string key;         // scoped: "sub.key"
        std::string file;
        int line = 0;
        std::string suggestion;  // "" where none is near
    };
    std::vector<UnusedEntry> unusedEntries(bool recursive = true) const;
    void markUsed(const std::string& key) const { used_.insert(key); }

private:
    friend class DictionaryParser;

    const Entry& lookupPrimitive(const std::string& key) const;

    std::string name_;
    std::shared_ptr<const std::string> file_;
    int startLine_ = 0;
    int endLine_ = 0;
    std::vector<Entry> entries_;
    mutable std::set<std::string> used_;
    mutable std::set<std::string> asked_;  // every keyword looked up, found or not
};

// ---------------------------------------------------------------------------

template<class T>
T Dictionary::get(const std::string& key) const
{
    const Entry& e = lookupPrimitive(key);
    TokenCursor cur(e.tokens(), e, *this);
    T value = EntryRead<T>::read(cur);
    cur.expectEnd();
    return value;
}

template<class T>
T Dictionary::getOrDefault(const std::string& key, const T& deflt) const
{
    return found(key) ? get<T>(key) : deflt;
}

template<class T>
bool Dictionary::readIfPresent(const std::string& key, T& value) const
{
    if (!found(key))
    {
        return false;
    }
    value = get<T>(key);
    return true;
}

template<class T>
T Dictionary::getCheck(const std::string& key, const std::function<bool(const T&)>& ok,
                       const std::string& requirement) const
{
    T value = get<T>(key);
    if (!ok(value))
    {
        fatal(key, "Entry '" + key + "' in dictionary " + name_ + " must be " + requirement
                       + ", found " + lookupEntry(key).valueText());
    }
    return value;
}

template<class T>
T Dictionary::getCheckOrDefault(const std::string& key, const T& deflt,
                                const std::function<bool(const T&)>& ok,
                                const std::string& requirement) const
{
    return found(key) ? getCheck<T>(key, ok, requirement) : deflt;
}

template<class T>
T Dictionary::getDimensioned(const std::string& key, const DimensionSet& dims) const
{
    const Entry& e = lookupPrimitive(key);
    TokenCursor cur(e.tokens(), e, *this);
    // Optional name (old OpenFOAM form "nu nu [..] v"), then optional [dims].
    if (cur.remaining() >= 2 && cur.peek().isWord() && cur.peekAt(1).isPunct('['))
    {
        cur.take();
    }
    if (!cur.atEnd() && cur.peek().isPunct('['))
    {
        const Token& open = cur.peek();
        const DimensionSet d = EntryRead<DimensionSet>::read(cur);
        if (d != dims)
        {
            fatalAt(open, key,
                    "Entry '" + key + "' in dictionary " + name_ + " has dimensions " + d.str()
                        + " but " + dims.str() + " are expected");
        }
    }
    T value = EntryRead<T>::read(cur);
    cur.expectEnd();
    return value;
}

template<class T>
T Dictionary::getDimensionedOrDefault(const std::string& key, const DimensionSet& dims,
                                      const T& deflt) const
{
    return found(key) ? getDimensioned<T>(key, dims) : deflt;
}

} // namespace sph
