// Values and error messages of sph::Expression.
#include "expressions/Expression.H"
#include "expressions/ExpressionError.H"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

using sph::Expression;
using sph::ExpressionError;
using sph::Vector;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace
{

constexpr double pi = 3.14159265358979323846;

// Runs make(), which must throw ExpressionError, and returns the error.
ExpressionError expectError(const std::function<void()>& make)
{
    try
    {
        make();
    }
    catch (const ExpressionError& err)
    {
        return err;
    }
    catch (const std::exception& other)
    {
        ADD_FAILURE() << "threw another exception: " << other.what();
        return ExpressionError("", -1, "wrong exception");
    }
    ADD_FAILURE() << "no ExpressionError thrown";
    return ExpressionError("", -1, "nothing thrown");
}

} // namespace


TEST(Expression, RayleighTaylorInterface)
{
    const Expression e("y > 1 - 0.15*sin(2*pi*x)");
    ASSERT_EQ(e.nResults(), 1);
    // At x = 0.25 the interface is at y = 0.85, at x = 0.75 at y = 1.15.
    EXPECT_EQ(e.value(Vector(0.25, 0.84, 0)), 0.0);
    EXPECT_EQ(e.value(Vector(0.25, 0.86, 0)), 1.0);
    EXPECT_EQ(e.value(Vector(0.75, 1.14, 0)), 0.0);
    EXPECT_EQ(e.value(Vector(0.75, 1.16, 0)), 1.0);
    // At x = 0 the interface is y = 1 and ">" is strict.
    EXPECT_EQ(e.value(Vector(0, 1.0, 0)), 0.0);
    EXPECT_EQ(e.value(Vector(0, 1.001, 0)), 1.0);
    EXPECT_EQ(e.value(Vector(0.5, 0.999, 0)), 0.0);
}

TEST(Expression, HydrostaticPressureLiteral)
{
    const Expression e("1000*9.81*(2 - y)");
    EXPECT_DOUBLE_EQ(e.value(Vector(0, 0, 0)), 19620.0);
    EXPECT_DOUBLE_EQ(e.value(Vector(5, 0.5, 3)), 14715.0);
    EXPECT_DOUBLE_EQ(e.value(Vector(0, 2, 0)), 0.0);
    EXPECT_DOUBLE_EQ(e.value(Vector(0, 3, 0)), -9810.0);
}

TEST(Expression, HydrostaticPressureNamedConstants)
{
    const Expression e("rho0*g*(H - y)", {{"rho0", 1000.0}, {"g", 9.81}, {"H", 2.0}});
    EXPECT_DOUBLE_EQ(e.value(Vector(0, 0, 0)), 19620.0);
    EXPECT_DOUBLE_EQ(e.value(Vector(0, 1.5, 0)), 4905.0);
    EXPECT_EQ(e.constants().at("rho0"), 1000.0);
}

TEST(Expression, AllVariablesAndTime)
{
    const Expression e("x + 10*y + 100*z + 1000*t");
    EXPECT_DOUBLE_EQ(e.value(Vector(1, 2, 3), 4), 4321.0);
    EXPECT_DOUBLE_EQ(e.value(Vector(1, 2, 3)), 321.0);
    EXPECT_EQ(Expression::variableNames(), (std::vector<std::string>{"x", "y", "z", "t"}));
}

TEST(Expression, MultiValuedVelocity)
{
    // A Taylor-Green-like vortex: three components.
    const Expression e("-sin(pi*x)*cos(pi*y), cos(pi*x)*sin(pi*y), 0");
    ASSERT_EQ(e.nResults(), 3);
    double u[3] = {7, 7, 7};
    e.evaluate(Vector(0.5, 0, 0), 0, u, 3);
    EXPECT_NEAR(u[0], -1.0, 1e-15);
    EXPECT_NEAR(u[1], 0.0, 1e-15);
    EXPECT_EQ(u[2], 0.0);
    e.evaluate(Vector(0.25, 0.5, 0), 0, u, 3);
    EXPECT_NEAR(u[0], -std::sin(pi / 4) * std::cos(pi / 2), 1e-15);
    EXPECT_NEAR(u[1], std::cos(pi / 4), 1e-15);
}

TEST(Expression, MultiValuedUsesTime)
{
    const Expression e("x*t, y*t");
    double v[2];
    e.evaluate(Vector(2, 3, 0), 0.5, v, 2);
    EXPECT_DOUBLE_EQ(v[0], 1.0);
    EXPECT_DOUBLE_EQ(v[1], 1.5);
}

TEST(Expression, SingleValueThroughEvaluate)
{
    const Expression e("2*x");
    double v = 0;
    e.evaluate(Vector(4, 0, 0), 0, &v, 1);
    EXPECT_EQ(v, 8.0);
}

TEST(Expression, ConstantsAndScientificNotation)
{
    EXPECT_DOUBLE_EQ(Expression("pi").value(Vector()), pi);
    EXPECT_DOUBLE_EQ(Expression("e").value(Vector()), std::exp(1.0));
    // The constant e must not break number literals with exponents.
    EXPECT_DOUBLE_EQ(Expression("1e-3 + 2.5E2").value(Vector()), 250.001);
    // muparser's own _pi has only 13 digits; pi must be the double nearest.
    EXPECT_EQ(Expression("pi").value(Vector()), pi);
}

TEST(Expression, Functions)
{
    const Vector p(-4, 9, 0.5);
    EXPECT_DOUBLE_EQ(Expression("sqrt(y)").value(p), 3.0);
    EXPECT_DOUBLE_EQ(Expression("abs(x)").value(p), 4.0);
    EXPECT_DOUBLE_EQ(Expression("sign(x)").value(p), -1.0);
    EXPECT_DOUBLE_EQ(Expression("min(x, y, z)").value(p), -4.0);
    EXPECT_DOUBLE_EQ(Expression("max(x, y, z)").value(p), 9.0);
    EXPECT_DOUBLE_EQ(Expression("exp(z*2)").value(p), std::exp(1.0));
    EXPECT_DOUBLE_EQ(Expression("cos(pi*z)^2 + 2^3").value(p), 8.0 + std::pow(std::cos(pi / 2), 2));
    EXPECT_DOUBLE_EQ(Expression("atan2(1, 1)").value(p), pi / 4);
}

TEST(Expression, ComparisonsLogicAndTernary)
{
    const Vector p(0.5, 1.5, 0);
    EXPECT_EQ(Expression("x < 1 && y > 1").value(p), 1.0);
    EXPECT_EQ(Expression("x > 1 && y > 1").value(p), 0.0);
    EXPECT_EQ(Expression("x > 1 || y > 1").value(p), 1.0);
    EXPECT_EQ(Expression("x > 1 || y > 2").value(p), 0.0);
    EXPECT_EQ(Expression("x == 0.5").value(p), 1.0);
    EXPECT_EQ(Expression("x != 0.5").value(p), 0.0);
    EXPECT_EQ(Expression("x <= 0.5 && y >= 1.5").value(p), 1.0);
    // A dam-break column: water density inside, air outside.
    const Expression rho("x <= 1 && y <= 2 ? 1000 : 1");
    EXPECT_EQ(rho.value(p), 1000.0);
    EXPECT_EQ(rho.value(Vector(1.5, 0, 0)), 1.0);
    EXPECT_EQ(rho.value(Vector(1.0, 2.0, 0)), 1000.0);
}

TEST(Expression, CopiesEvaluateTheSame)
{
    Expression copy("0");
    {
        const Expression original("x*x + c", {{"c", 1.0}});
        EXPECT_DOUBLE_EQ(original.value(Vector(3, 0, 0)), 10.0);
        copy = original;
        const Expression second(original);
        EXPECT_DOUBLE_EQ(second.value(Vector(2, 0, 0)), 5.0);
    }
    // The original is gone: the copy must not depend on it.
    EXPECT_EQ(copy.text(), "x*x + c");
    EXPECT_DOUBLE_EQ(copy.value(Vector(4, 0, 0)), 17.0);
}

TEST(Expression, ManyExpressionsAlternating)
{
    // More expressions than one thread caches engines for: evicted engines
    // must be rebuilt with the right text.
    std::vector<Expression> exprs;
    for (int i = 0; i < 150; ++i)
    {
        exprs.emplace_back("x + " + std::to_string(i));
    }
    for (int round = 0; round < 2; ++round)
    {
        for (int i = 0; i < 150; ++i)
        {
            ASSERT_EQ(exprs[i].value(Vector(0.5, 0, 0)), 0.5 + i);
        }
    }
}


// Errors ----------------------------------------------------------------------

TEST(ExpressionErrors, SyntaxErrorNamesTextAndPosition)
{
    const ExpressionError err = expectError([] { Expression("2*(x + 1"); });
    EXPECT_THAT(err.what(), StartsWith("in expression \"2*(x + 1\": "));
    EXPECT_THAT(err.what(), HasSubstr("Missing parenthesis"));
    EXPECT_THAT(err.what(), HasSubstr("position"));
    EXPECT_EQ(err.expression(), "2*(x + 1");
    EXPECT_GE(err.position(), 0);
}

TEST(ExpressionErrors, UnexpectedEnd)
{
    const ExpressionError err = expectError([] { Expression("1 +"); });
    EXPECT_THAT(err.what(), StartsWith("in expression \"1 +\": "));
    // muparser counts the end one past the last character.
    EXPECT_THAT(err.what(), HasSubstr("Unexpected end of expression at position 4"));
    EXPECT_EQ(err.position(), 4);
}

TEST(ExpressionErrors, UnknownFunction)
{
    const ExpressionError err = expectError([] { Expression("y > 1 - 0.15*sinn(2*pi*x)"); });
    EXPECT_THAT
    (
        err.what(),
        StartsWith("in expression \"y > 1 - 0.15*sinn(2*pi*x)\": Unexpected token \"sinn\" found at position 13.")
    );
    EXPECT_THAT(err.what(), HasSubstr("Unknown function \"sinn\""));
    // The list of functions helps spot the typo.
    EXPECT_THAT(err.what(), HasSubstr("sin"));
    EXPECT_THAT(err.what(), HasSubstr("sqrt"));
    EXPECT_EQ(err.position(), 13);
}

TEST(ExpressionErrors, UnknownVariableListsValidNames)
{
    const ExpressionError err = expectError([] { Expression("rho0*g*(H - w)", {{"rho0", 1000.0}, {"g", 9.81}, {"H", 2.0}}); });
    EXPECT_THAT(err.what(), StartsWith("in expression \"rho0*g*(H - w)\": "));
    EXPECT_THAT(err.what(), HasSubstr("Unknown variable \"w\""));
    EXPECT_THAT(err.what(), HasSubstr("position 12"));
    EXPECT_THAT(err.what(), HasSubstr("x, y, z, t, pi, e"));
    EXPECT_THAT(err.what(), HasSubstr("rho0"));
    EXPECT_THAT(err.what(), HasSubstr("H"));
    EXPECT_EQ(err.position(), 12);
}

TEST(ExpressionErrors, UndefinedConstantIsUnknownVariable)
{
    // Without the constants map, rho0 is an unknown name, not silently 0.
    const ExpressionError err = expectError([] { Expression("rho0*9.81"); });
    EXPECT_THAT(err.what(), HasSubstr("Unknown variable \"rho0\""));
}

TEST(ExpressionErrors, FunctionWithoutArguments)
{
    const ExpressionError err = expectError([] { Expression("sin + 1"); });
    EXPECT_THAT(err.what(), HasSubstr("\"sin\" is a function"));
}

TEST(ExpressionErrors, TooManyArguments)
{
    const ExpressionError err = expectError([] { Expression("sin(x, y)"); });
    EXPECT_THAT(err.what(), HasSubstr("Too many parameters for function \"sin\""));
}

TEST(ExpressionErrors, EmptyText)
{
    for (const std::string text : {"", "   ", "\t"})
    {
        const ExpressionError err = expectError([&] { Expression e(text); });
        EXPECT_THAT(err.what(), HasSubstr("the expression is empty")) << '"' << text << '"';
        EXPECT_THAT(err.what(), StartsWith("in expression \"" + text + "\""));
        EXPECT_EQ(err.position(), -1);
    }
}

TEST(ExpressionErrors, TwoResultsWhereOneExpected)
{
    const Expression e("x, y");
    ASSERT_EQ(e.nResults(), 2);
    const ExpressionError err = expectError([&] { e.value(Vector(1, 2, 3)); });
    EXPECT_THAT(err.what(), StartsWith("in expression \"x, y\": "));
    EXPECT_THAT(err.what(), HasSubstr("gives 2 values"));
    EXPECT_THAT(err.what(), HasSubstr("single value is expected"));
}

TEST(ExpressionErrors, WrongCountToEvaluate)
{
    const Expression e("x, y, z");
    double out[2];
    const ExpressionError err = expectError([&] { e.evaluate(Vector(), 0, out, 2); });
    EXPECT_THAT(err.what(), HasSubstr("gives 3 value(s) where 2 are expected"));
}

TEST(ExpressionErrors, LoneAssignmentRejected)
{
    const ExpressionError err = expectError([] { Expression("y = 1"); });
    EXPECT_THAT(err.what(), HasSubstr("assignment \"=\" at position 2"));
    EXPECT_THAT(err.what(), HasSubstr("\"==\""));
    EXPECT_EQ(err.position(), 2);
    // The comparisons containing "=" are still fine.
    EXPECT_NO_THROW(Expression("x == 1 || x <= 2 || x >= 3 || x != 4"));
}

TEST(ExpressionErrors, ConstantClashesWithVariable)
{
    const ExpressionError err = expectError([] { Expression("x + 1", {{"x", 2.0}}); });
    EXPECT_THAT(err.what(), HasSubstr("constant \"x\" clashes with a built-in name"));
    const ExpressionError err2 = expectError([] { Expression("pi", {{"pi", 3.0}}); });
    EXPECT_THAT(err2.what(), HasSubstr("constant \"pi\""));
}

TEST(ExpressionErrors, InvalidConstantName)
{
    const ExpressionError err = expectError([] { Expression("1", {{"rho 0", 2.0}}); });
    EXPECT_THAT(err.what(), HasSubstr("invalid constant name \"rho 0\""));
}

TEST(ExpressionErrors, IsARuntimeError)
{
    EXPECT_THROW(Expression("x +* y"), std::runtime_error);
    EXPECT_THROW(Expression("2x"), ExpressionError);
}
