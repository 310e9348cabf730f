#include "Entry.H"
#include "Dictionary.H"

namespace sph
{

Entry::Entry(std::string keyword, std::vector<Token> tokens, std::shared_ptr<const std::string> file,
             int line, bool pattern)
    : keyword_(std::move(keyword)), tokens_(std::move(tokens)), file_(std::move(file)), line_(line),
      pattern_(pattern)
{
}

Entry::Entry(std::string keyword, const Dictionary& dict, bool pattern)
    : keyword_(std::move(keyword)), dict_(std::make_unique<Dictionary>(dict)), line_(dict.startLine()),
      pattern_(pattern)
{
}

Entry::Entry(const Entry& e)
    : keyword_(e.keyword_), tokens_(e.tokens_),
      dict_(e.dict_ ? std::make_unique<Dictionary>(*e.dict_) : nullptr), file_(e.file_),
      line_(e.line_), pattern_(e.pattern_)
{
}

Entry& Entry::operator=(const Entry& e)
{
    if (this != &e)
    {
        Entry copy(e);
        *this = std::move(copy);
    }
    return *this;
}

Entry::~Entry() = default;

const std::string& Entry::fileName() const
{
    if (dict_)
    {
        return dict_->fileName();
    }
    static const std::string unknown("<unknown>");
    return file_ ? *file_ : unknown;
}

std::string Entry::valueText() const
{
    std::string s;
    const Token* prev = nullptr;
    for (const Token& t : tokens_)
    {
        const bool noSpace = !prev || prev->isPunct('(') || prev->isPunct('[') || prev->isPunct('{')
            || t.isPunct(')') || t.isPunct(']') || t.isPunct('}')
            || (prev->isNumber() && (t.isPunct('(') || t.isPunct('{')) && prev->integer);
        if (!noSpace)
        {
            s += ' ';
        }
        s += t.spelling();
        prev = &t;
    }
    return s;
}

} // namespace sph
