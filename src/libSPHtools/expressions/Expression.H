#pragma once
// An initial-condition expression such as "y > 1 - 0.15*sin(2*pi*x)" or
// "1000*9.81*(2 - y)", evaluated at a point and a time through muparser.
//
// Names known to an expression:
//   variables  x, y, z, t        (set for each evaluation)
//   constants  pi, e             (pi to full double precision: muparser's
//                                 own _pi has only 13 digits)
//              and the named constants given to the constructor
//   operators  + - * / ^, comparisons < <= > >= == !=, && ||, c ? a : b
//   functions  those muparser defines: sin cos tan asin acos atan atan2
//              sinh cosh tanh asinh acosh atanh exp ln log log2 log10 sqrt
//              abs sign rint min max sum avg
// Comparisons and logical operators give 1 or 0. A comma-separated list
// ("1 - y, 0, 0") gives several results, read with evaluate().
//
// All errors are found by the constructor, which throws ExpressionError: a
// syntax error, an unknown variable or function, an empty text, or a lone
// "=" (muparser would take it as an assignment to x, y, z or t and silently
// give the assigned value; "==" is the comparison).
//
// Thread safety: evaluate() and value() may be called concurrently from any
// number of threads on the same Expression. muparser binds variables by
// address and evaluates on a stack held inside the parser, so one mu::Parser
// cannot serve two threads; each thread therefore compiles its own parser on
// its first call and keeps it in a thread-local cache (a few microseconds
// once per thread and expression). Copies share that cache: an Expression is
// immutable, so copying it is cheap and safe.
#include "core/Vector.H"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sph
{

class Expression
{
public:
    // Throws ExpressionError when the text does not compile or a constant
    // name is unusable (it clashes with x, y, z, t, pi, e or is not a name).
    explicit Expression(const std::string& text, const std::map<std::string, double>& constants = {});

    const std::string& text() const { return text_; }
    const std::map<std::string, double>& constants() const { return constants_; }

    // How many comma-separated results the expression gives.
    int nResults() const { return nResults_; }

    // Writes the n results at point p and time t to out[0..n-1]; n must equal
    // nResults() (ExpressionError otherwise), so that a vector field cannot
    // be read from a scalar expression by accident.
    void evaluate(const Vector& p, double t, double* out, int n) const;

    // The single result; ExpressionError when nResults() != 1.
    double value(const Vector& p, double t = 0) const;

    // x, y, z, t: the names evaluate() sets.
    static const std::vector<std::string>& variableNames();

private:
    // One compiled mu::Parser with the variables it reads (Expression.C).
    struct Engine;

    // The calling thread's engine for this expression, compiled on first use.
    Engine& engine() const;

    std::string text_;
    std::map<std::string, double> constants_;
    int nResults_ = 0;
    // Identifies the (immutable) text and constants in the thread-local
    // caches; unique for the process, so a destroyed expression's address
    // being reused cannot pick up its stale engine.
    std::uint64_t id_ = 0;
};

} // namespace sph
