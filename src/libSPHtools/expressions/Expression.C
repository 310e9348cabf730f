#include "expressions/Expression.H"
#include "expressions/ExpressionError.H"

#include <muParser.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace sph
{

namespace
{

constexpr double piValue = 3.14159265358979323846;

// Engines kept per thread before the cache is emptied: bounds the memory held
// for expressions that no longer exist (an evicted engine is simply compiled
// again when it is needed).
constexpr std::size_t maxEnginesPerThread = 64;

const std::vector<std::string>& builtinConstantNames()
{
    static const std::vector<std::string> names{"pi", "e"};
    return names;
}

// muparser does not document building a parser as thread-safe, and it keeps
// static state next to the per-parser one; compiling is rare (once per
// thread and expression), so it is simply serialised.
std::mutex& compileMutex()
{
    static std::mutex m;
    return m;
}

std::uint64_t nextId()
{
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

bool isBlank(const std::string& s)
{
    return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; });
}

// Column of an "=" that is not part of "==", "<=", ">=" or "!=", or -1.
int loneAssignment(const std::string& s)
{
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        if (s[i] != '=')
        {
            continue;
        }
        if (i + 1 < s.size() && s[i + 1] == '=')
        {
            ++i;
            continue;
        }
        const char prev = i > 0 ? s[i - 1] : ' ';
        if (prev == '<' || prev == '>' || prev == '!')
        {
            continue;
        }
        return static_cast<int>(i);
    }
    return -1;
}

std::string joined(const std::vector<std::string>& names)
{
    std::string s;
    for (const auto& n : names)
    {
        s += (s.empty() ? "" : ", ") + n;
    }
    return s;
}

bool isName(const std::string& token, const std::string& nameChars)
{
    return !token.empty() && token.find_first_not_of(nameChars) == std::string::npos;
}

std::vector<std::string> knownNames(const std::map<std::string, double>& constants)
{
    std::vector<std::string> names = Expression::variableNames();
    names.insert(names.end(), builtinConstantNames().begin(), builtinConstantNames().end());
    for (const auto& c : constants)
    {
        names.push_back(c.first);
    }
    return names;
}

// muparser reports an unknown name as "Unexpected token": say whether it was
// taken for a variable or a function and list what would have been valid,
// which is what a user mistyping "sinn" or "rho0" needs to see.
ExpressionError translate
(
    const mu::ParserError& err,
    const mu::Parser& parser,
    const std::string& text,
    const std::map<std::string, double>& constants
)
{
    std::string msg = err.GetMsg();
    const std::string token = err.GetToken();
    const int pos = err.GetPos();

    if (err.GetCode() == mu::ecUNASSIGNABLE_TOKEN && isName(token, parser.ValidNameChars()))
    {
        bool called = false;
        if (pos >= 0 && static_cast<std::size_t>(pos) <= text.size() && text.compare(pos, token.size(), token) == 0)
        {
            const std::size_t next = text.find_first_not_of(" \t", pos + token.size());
            called = next != std::string::npos && text[next] == '(';
        }

        std::vector<std::string> functions;
        for (const auto& f : parser.GetFunDef())
        {
            functions.push_back(f.first);
        }

        if (std::find(functions.begin(), functions.end(), token) != functions.end())
        {
            msg += " \"" + token + "\" is a function and needs its arguments: " + token + "(...)";
        }
        else if (called)
        {
            msg += " Unknown function \"" + token + "\"; the functions are " + joined(functions);
        }
        else
        {
            msg += " Unknown variable \"" + token + "\"; the valid names are " + joined(knownNames(constants));
        }
    }
    return ExpressionError(text, pos, msg);
}

} // namespace


struct Expression::Engine
{
    // muparser reads the variables through these addresses: an Engine must
    // never be copied or moved.
    double x = 0, y = 0, z = 0, t = 0;
    mu::Parser parser;
    int nResults = 0;

    Engine(const std::string& text, const std::map<std::string, double>& constants)
    {
        for (const auto& c : constants)
        {
            try
            {
                parser.DefineConst(c.first, c.second);
            }
            catch (const mu::ParserError& err)
            {
                throw ExpressionError(text, -1, "invalid constant name \"" + c.first + "\": " + err.GetMsg());
            }
        }
        try
        {
            parser.DefineVar("x", &x);
            parser.DefineVar("y", &y);
            parser.DefineVar("z", &z);
            parser.DefineVar("t", &t);
            parser.DefineConst("pi", piValue);
            parser.DefineConst("e", std::exp(1.0));
            parser.SetExpr(text);
            // The first Eval compiles to bytecode and finds every syntax
            // error, unknown name and the number of results.
            parser.Eval(nResults);
        }
        catch (const mu::ParserError& err)
        {
            throw translate(err, parser, text, constants);
        }
    }

    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    void set(const Vector& p, double time)
    {
        x = p.x;
        y = p.y;
        z = p.z;
        t = time;
    }
};


const std::vector<std::string>& Expression::variableNames()
{
    static const std::vector<std::string> names{"x", "y", "z", "t"};
    return names;
}


Expression::Expression(const std::string& text, const std::map<std::string, double>& constants)
:
    text_(text),
    constants_(constants),
    id_(nextId())
{
    if (isBlank(text_))
    {
        throw ExpressionError(text_, -1, "the expression is empty");
    }
    for (const auto& c : constants_)
    {
        const auto& vars = variableNames();
        const auto& builtins = builtinConstantNames();
        if
        (
            std::find(vars.begin(), vars.end(), c.first) != vars.end()
         || std::find(builtins.begin(), builtins.end(), c.first) != builtins.end()
        )
        {
            throw ExpressionError
            (
                text_, -1,
                "constant \"" + c.first + "\" clashes with a built-in name (" + joined(knownNames({})) + ")"
            );
        }
    }
    const int eq = loneAssignment(text_);
    if (eq >= 0)
    {
        throw ExpressionError
        (
            text_, eq, "assignment \"=\" at position " + std::to_string(eq) + " is not allowed; use \"==\" to compare"
        );
    }

    std::lock_guard<std::mutex> lock(compileMutex());
    const Engine probe(text_, constants_);
    nResults_ = probe.nResults;
}


Expression::Engine& Expression::engine() const
{
    struct Cache
    {
        std::uint64_t lastId = 0;
        Engine* last = nullptr;
        std::unordered_map<std::uint64_t, std::unique_ptr<Engine>> engines;
    };
    thread_local Cache cache;

    // Most loops evaluate one expression many times in a row.
    if (cache.last && cache.lastId == id_)
    {
        return *cache.last;
    }

    auto it = cache.engines.find(id_);
    if (it == cache.engines.end())
    {
        if (cache.engines.size() >= maxEnginesPerThread)
        {
            cache.engines.clear();
        }
        std::unique_ptr<Engine> compiled;
        {
            std::lock_guard<std::mutex> lock(compileMutex());
            compiled = std::make_unique<Engine>(text_, constants_);
        }
        it = cache.engines.emplace(id_, std::move(compiled)).first;
    }
    cache.lastId = id_;
    cache.last = it->second.get();
    return *cache.last;
}


void Expression::evaluate(const Vector& p, double t, double* out, int n) const
{
    if (n != nResults_)
    {
        throw ExpressionError
        (
            text_, -1,
            "gives " + std::to_string(nResults_) + " value(s) where " + std::to_string(n) + " are expected"
        );
    }
    Engine& e = engine();
    e.set(p, t);
    try
    {
        int count = 0;
        const double* results = e.parser.Eval(count);
        std::copy(results, results + std::min(count, n), out);
    }
    catch (const mu::ParserError& err)
    {
        throw ExpressionError(text_, err.GetPos(), err.GetMsg());
    }
}


double Expression::value(const Vector& p, double t) const
{
    if (nResults_ != 1)
    {
        throw ExpressionError
        (
            text_, -1,
            "gives " + std::to_string(nResults_) + " values (a comma-separated list) where a single value is expected"
        );
    }
    Engine& e = engine();
    e.set(p, t);
    try
    {
        return e.parser.Eval();
    }
    catch (const mu::ParserError& err)
    {
        throw ExpressionError(text_, err.GetPos(), err.GetMsg());
    }
}

} // namespace sph
