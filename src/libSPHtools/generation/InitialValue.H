#pragma once
// An initial field value given in a dictionary either as a constant or as an
// expression of x, y, z (and t = 0):
//
//   p   0;                                  rho  "1000*(1 + 0.01*y)";
//   U   (1 0 0);                            U    ("0.5*sign(y)" "0" "0");
//   U   "0.5*sign(y), 0.01*sin(2*pi*x), 0";
//
// $macros inside the strings are expanded by the dictionary reader.
#include "Dictionary.H"
#include "expressions/Expression.H"

#include <memory>
#include <string>
#include <vector>

namespace sph
{

class ScalarInitialValue
{
public:
    // Absent keyword: the constant deflt.
    ScalarInitialValue(const Dictionary& dict, const std::string& key, double deflt);

    double operator()(const Vector& x) const { return expr_ ? expr_->value(x, 0) : value_; }
    bool isConstant() const { return !expr_; }
    std::string describe() const;

private:
    double value_ = 0;
    std::shared_ptr<Expression> expr_;
};

class VectorInitialValue
{
public:
    VectorInitialValue(const Dictionary& dict, const std::string& key, const Vector& deflt);

    Vector operator()(const Vector& x) const;
    bool isConstant() const { return expr_.empty() && !single_; }
    bool given() const { return given_; }
    std::string describe() const;

private:
    Vector value_;
    std::vector<std::shared_ptr<Expression>> expr_;  // one per component
    std::shared_ptr<Expression> single_;             // "a, b, c"
    bool given_ = false;
};

// A boolean expression ("y > 1 - 0.15*sin(2*pi*x)"), non-zero = true.
std::shared_ptr<Expression> expressionFromEntry(const Dictionary& dict, const std::string& key, int nResults);

} // namespace sph
