#include "DimensionSet.H"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace sph
{

bool DimensionSet::operator==(const DimensionSet& b) const
{
    for (int i = 0; i < nDimensions; ++i)
    {
        if (std::abs(exponents_[i] - b.exponents_[i]) > 1e-10)
        {
            return false;
        }
    }
    return true;
}

std::string DimensionSet::str() const
{
    std::ostringstream os;
    os << '[';
    for (int i = 0; i < nDimensions; ++i)
    {
        os << (i ? " " : "") << exponents_[i];
    }
    os << ']';
    return os.str();
}

static bool parseNumber(const std::string& s, double& v)
{
    if (s.empty())
    {
        return false;
    }
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end && *end == '\0';
}

// Base and derived units a user may write inside [...].
static const std::map<std::string, DimensionSet>& unitTable()
{
    static const std::map<std::string, DimensionSet> table{
        {"kg", {1, 0, 0}},    {"m", {0, 1, 0}},    {"s", {0, 0, 1}},
        {"K", {0, 0, 0, 1}},  {"mol", {0, 0, 0, 0, 1}}, {"A", {0, 0, 0, 0, 0, 1}},
        {"cd", {0, 0, 0, 0, 0, 0, 1}}, {"N", {1, 1, -2}}, {"Pa", {1, -1, -2}},
        {"J", {1, 2, -2}},    {"W", {1, 2, -3}},   {"-", {0, 0, 0}}};
    return table;
}

DimensionSet DimensionSet::parse(const std::string& inside)
{
    std::istringstream is(inside);
    std::vector<std::string> words;
    for (std::string w; is >> w;)
    {
        words.push_back(w);
    }
    if (words.empty())
    {
        return DimensionSet();
    }

    double v;
    if (parseNumber(words[0], v))
    {
        if (words.size() != 5 && words.size() != 7)
        {
            throw std::invalid_argument("dimensions need 5 or 7 exponents, found "
                                        + std::to_string(words.size()));
        }
        DimensionSet d;
        for (std::size_t i = 0; i < words.size(); ++i)
        {
            if (!parseNumber(words[i], d.exponents_[i]))
            {
                throw std::invalid_argument("dimension exponent '" + words[i] + "' is not a number");
            }
        }
        return d;
    }

    // Unit form: factors separated by spaces, '*' or '/'; each "unit" or "unit^p".
    DimensionSet d;
    std::string text = inside;
    int sign = 1;
    std::string factor;
    auto flush = [&](int nextSign) {
        if (!factor.empty())
        {
            std::string unit = factor;
            double power = 1;
            const auto caret = factor.find('^');
            if (caret != std::string::npos)
            {
                unit = factor.substr(0, caret);
                if (!parseNumber(factor.substr(caret + 1), power))
                {
                    throw std::invalid_argument("bad power in unit '" + factor + "'");
                }
            }
            const auto it = unitTable().find(unit);
            if (it == unitTable().end())
            {
                throw std::invalid_argument("unknown unit '" + unit
                                            + "' (known: kg m s K mol A cd N Pa J W)");
            }
            for (int i = 0; i < nDimensions; ++i)
            {
                d.exponents_[i] += sign * power * it->second.exponents_[i];
            }
            factor.clear();
        }
        sign = nextSign;
    };
    for (char c : text)
    {
        if (c == '/')
        {
            flush(-1);
        }
        else if (c == '*' || c == ' ' || c == '\t')
        {
            flush(sign);
        }
        else
        {
            factor += c;
        }
    }
    flush(1);
    return d;
}

} // namespace sph
